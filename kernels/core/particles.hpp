// Structure-of-arrays particle storage: one Kokkos View per field, in the default memory space.
// Storage is ordered by kind, walls first: [wall | fluid], so each model launches over one range.
// Views are allocated with a capacity >= n so particles can be added without reallocating.
#pragma once
#include <Kokkos_Core.hpp>

#include <type_traits>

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

  // Calls f(label, view) for every field: one list for allocation, growth and reordering.
  template <class F>
  void for_each_field(F&& f) {
    f("geosph::x", x);
    f("geosph::v", v);
    f("geosph::a", a);
    f("geosph::vg", vg);
    f("geosph::x0", x0);
    f("geosph::v0", v0);
    f("geosph::rho0", rho0);
    f("geosph::m", m);
    f("geosph::rho", rho);
    f("geosph::drho", drho);
    f("geosph::p", p);
    f("geosph::mat", mat);
    f("geosph::kind", kind);
  }

  void allocate(int cap) {
    for_each_field([cap](const auto& label, auto& view) {  // label: a string literal
      using V = std::decay_t<decltype(view)>;
      view = V(label, cap);
    });
  }

  // Grow all fields to hold at least `cap` particles, keeping the first n.
  void reserve(int cap) {
    if (cap <= capacity()) return;
    for_each_field([cap](const char*, auto& view) { Kokkos::resize(view, cap); });
  }
};

}  // namespace geosph
