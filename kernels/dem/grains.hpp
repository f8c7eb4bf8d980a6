// Structure-of-arrays storage of DEM grains: disks in 2D (one rotation component), spheres in 3D
// (three). Grains have their own store and neighbour table rather than widening Particles: they
// carry rotation, radius and per-contact history that SPH particles do not.
//
// Contacts live in a fixed-width table of `slots` entries per grain, sorted by the partner's
// persistent id: nbr holds the partner's storage index, nbr_id its id, and hist_t / hist_r the
// tangential displacement and rolling moment of that contact, kept (and updated) in the row of
// the pair's lower id.
// Analytic walls keep their history in wall_t / wall_r, one slot per wall.
#pragma once
#include <Kokkos_Core.hpp>
#include <string>
#include <type_traits>

#include "core/field_io.hpp"
#include "core/real.hpp"

namespace geosph {

// Rotation components: 1 in 2D (about z), 3 in 3D.
template <int D>
constexpr int spin_dim = D == 3 ? 3 : 1;

template <int D>
struct Grains {
  static constexpr int W = spin_dim<D>;
  Kokkos::View<Real* [D]> x;   // centre
  Kokkos::View<Real* [D]> v;   // velocity
  Kokkos::View<Real* [W]> w;   // angular velocity
  Kokkos::View<Real* [D]> f;   // force of the last evaluation (contacts, walls, gravity)
  Kokkos::View<Real* [W]> tq;  // torque of the last evaluation
  Kokkos::View<Real*> radius;
  Kokkos::View<Real*> m;          // mass
  Kokkos::View<Real*> inertia;    // moment of inertia (2/5 m R^2 sphere, 1/2 m R^2 disk)
  Kokkos::View<int*> mat;         // grain material index
  Kokkos::View<int*> id;          // persistent id, 0 .. n_made - 1
  Kokkos::View<Real* [D]> x_ref;  // positions when the neighbour table was built (Verlet skin)
  Kokkos::View<int*> nn;          // neighbour-table entries in use
  Kokkos::View<int**> nbr;        // partner storage index per slot
  Kokkos::View<int**> nbr_id;     // partner id per slot (ascending)
  Kokkos::View<Real**> hist_t;    // tangential displacement per slot, D components
  Kokkos::View<Real**> hist_r;    // rolling moment per slot (EPSD), W components
  Kokkos::View<Real**> wall_t;    // tangential displacement per analytic wall, D components
  Kokkos::View<Real**> wall_r;    // rolling moment per analytic wall, W components
  // Each pair is evaluated once, by its lower-id grain, into one entry of the compact pair
  // buffers (rows of upper partners back to back); both grains find it through pair_of.
  Kokkos::View<int**> pair_of;      // pair-buffer entry of slot s
  Kokkos::View<int*> first_upper;   // first slot whose partner has a higher id
  Kokkos::View<int*> pair_start;    // first pair-buffer entry of the grain's upper partners
  Kokkos::View<Real* [D]> pair_f;   // force on the lower-id grain (not per grain: sized by pairs)
  Kokkos::View<Real* [W]> pair_ta;  // torque on the lower-id grain
  Kokkos::View<Real* [W]> pair_tb;  // torque on the higher-id grain
  int n = 0;
  int slots = 0;
  int walls = 0;

  int capacity() const { return int(m.extent(0)); }

  template <class F>
  void for_each_field(F&& f) {
    fields_of(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    fields_of(*this, f);
  }

  void allocate(int cap, int contact_slots, int n_walls) {
    slots = contact_slots;
    walls = n_walls;
    for_each_field([&](const char* label, auto& view, FieldIo) {
      using V = std::decay_t<decltype(view)>;
      if constexpr (int(V::rank_dynamic) == 2) {
        view = V(std::string(label), cap, columns(&view));
      } else {
        view = V(std::string(label), cap);
      }
    });
  }

 private:
  // Column counts of the tables whose width is known at run time only (host, at allocation).
  int columns(const void* table) const {
    const int wk = walls > 0 ? walls : 1;
    if (table == &hist_t) return slots * D;
    if (table == &hist_r) return slots * W;
    if (table == &wall_t) return wk * D;
    if (table == &wall_r) return wk * W;
    return slots;  // nbr, nbr_id, pair_of
  }

  // Snapshot datasets are the state a restart needs; nbr is rebuilt from nbr_id.
  template <class Self, class F>
  static void fields_of(Self& G, F& f) {
    using S = FieldIo::Shown;
    f("geosph::dem::x", G.x, FieldIo{"position", S::Geometry});
    f("geosph::dem::v", G.v, FieldIo{"velocity", S::Vector});
    f("geosph::dem::w", G.w, FieldIo{"angular_velocity", D == 3 ? S::Vector : S::Scalar});
    f("geosph::dem::f", G.f, FieldIo{"force", S::Vector});
    f("geosph::dem::tq", G.tq, FieldIo{"torque", D == 3 ? S::Vector : S::Scalar});
    f("geosph::dem::radius", G.radius, FieldIo{"radius", S::Scalar});
    f("geosph::dem::m", G.m, FieldIo{"mass", S::Scalar});
    f("geosph::dem::inertia", G.inertia, FieldIo{"moment_of_inertia", S::No});
    f("geosph::dem::mat", G.mat, FieldIo{"material", S::Scalar});
    f("geosph::dem::id", G.id, FieldIo{"id", S::Scalar});
    f("geosph::dem::x_ref", G.x_ref, FieldIo{"list_position", S::No});
    f("geosph::dem::nn", G.nn, FieldIo{"contact_slots_used", S::No});
    f("geosph::dem::nbr", G.nbr, FieldIo{});
    f("geosph::dem::nbr_id", G.nbr_id, FieldIo{"contact_partner_id", S::No});
    f("geosph::dem::hist_t", G.hist_t, FieldIo{"contact_tangential", S::No});
    f("geosph::dem::hist_r", G.hist_r, FieldIo{"contact_rolling", S::No});
    f("geosph::dem::wall_t", G.wall_t, FieldIo{"wall_tangential", S::No});
    f("geosph::dem::wall_r", G.wall_r, FieldIo{"wall_rolling", S::No});
    f("geosph::dem::pair_of", G.pair_of, FieldIo{});
    f("geosph::dem::first_upper", G.first_upper, FieldIo{});
  }
};

}  // namespace geosph
