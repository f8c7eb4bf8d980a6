// Structure-of-arrays particle storage: one Kokkos View per field, in the default memory space.
// Storage is ordered by kind, walls first: [wall | fluid], so each model launches over one range.
// Views are allocated with a capacity >= n so particles can be added without reallocating.
#pragma once
#include <Kokkos_Core.hpp>

#include "core/real.hpp"

namespace geosph {

enum class Kind : int { Wall = 0, Fluid = 1 };

using ScalarView = Kokkos::View<Real*>;
using IntView = Kokkos::View<int*>;
template <int D> using VectorView = Kokkos::View<Real* [D]>;

template <int D>
struct Particles {
  VectorView<D> x;    // position
  VectorView<D> v;    // velocity (walls: prescribed wall velocity)
  VectorView<D> a;    // acceleration from the last force evaluation (walls: wall acceleration)
  VectorView<D> vg;   // walls only: velocity seen by the viscous term (Adami 2012 extrapolation)
  VectorView<D> x0;   // integrator: position at the start of the step
  VectorView<D> v0;   // integrator: velocity at the start of the step
  ScalarView rho0;    // integrator: density at the start of the step
  ScalarView m;       // mass
  ScalarView rho;     // density (walls: from the extrapolated pressure)
  ScalarView drho;    // density rate from the last force evaluation
  ScalarView p;       // pressure
  IntView mat;        // index into the material table of the particle's kind
  IntView kind;       // Kind
  int n = 0;          // particles in use
  int n_wall = 0;     // walls are [0, n_wall), fluid [n_wall, n)

  int capacity() const { return int(m.extent(0)); }
  int fluid_begin() const { return n_wall; }
  int fluid_end() const { return n; }

  // Grow all fields to hold at least `cap` particles, keeping the first n.
  void reserve(int cap) {
    if (cap <= capacity()) return;
    Kokkos::resize(x, cap);
    Kokkos::resize(v, cap);
    Kokkos::resize(a, cap);
    Kokkos::resize(vg, cap);
    Kokkos::resize(x0, cap);
    Kokkos::resize(v0, cap);
    Kokkos::resize(rho0, cap);
    Kokkos::resize(m, cap);
    Kokkos::resize(rho, cap);
    Kokkos::resize(drho, cap);
    Kokkos::resize(p, cap);
    Kokkos::resize(mat, cap);
    Kokkos::resize(kind, cap);
  }

  void allocate(int cap) {
    x = VectorView<D>("geosph::x", cap);
    v = VectorView<D>("geosph::v", cap);
    a = VectorView<D>("geosph::a", cap);
    vg = VectorView<D>("geosph::vg", cap);
    x0 = VectorView<D>("geosph::x0", cap);
    v0 = VectorView<D>("geosph::v0", cap);
    rho0 = ScalarView("geosph::rho0", cap);
    m = ScalarView("geosph::m", cap);
    rho = ScalarView("geosph::rho", cap);
    drho = ScalarView("geosph::drho", cap);
    p = ScalarView("geosph::p", cap);
    mat = IntView("geosph::mat", cap);
    kind = IntView("geosph::kind", cap);
  }
};

}  // namespace geosph
