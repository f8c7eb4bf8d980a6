// What the grain kernels read besides the grains: contact-law tables, walls, gravity, the
// periodic box and the local damping. Filled on the host once (src/dem/), Views on device.
#pragma once
#include <Kokkos_Core.hpp>

#include "core/real.hpp"
#include "dem/contact_law.hpp"
#include "dem/vec3.hpp"

namespace geosph {

struct DemParams {
  Kokkos::View<ContactLaw*> laws;  // grain-grain law of materials (p, q): laws(p * materials + q)
  Kokkos::View<ContactLaw*>
      wall_laws;  // wall k with grain material p: wall_laws(k * materials + p)
  Kokkos::View<WallPlane*> walls;
  int materials = 0;
  int n_walls = 0;
  Real gravity[3] = {0, 0, 0};
  Real lo[3] = {0, 0, 0};      // domain lower corner
  Real length[3] = {0, 0, 0};  // domain edge lengths (minimum image on periodic axes)
  int periodic[3] = {0, 0, 0};
  Real local_damping = 0;  // Cundall's non-viscous damping coefficient (0: off)
  int has_box = 0;         // box[0] controls some of the walls
  Kokkos::View<BoxControl*> box;
  Kokkos::View<double*>
      wall_load;  // per wall: elastic normal force, contact stiffness, stiffness x grain speed
  Kokkos::View<double*>
      wall_load_blocks;  // the wall loads' block sums (core/ordered_sum.hpp), kept

  KOKKOS_INLINE_FUNCTION static Vec3 wall_point(const WallPlane& w) {
    return vec3(w.p[0], w.p[1], w.p[2]);
  }

  KOKKOS_INLINE_FUNCTION void minimum_image(Vec3& d, int dim) const {
    for (int a = 0; a < dim; ++a) {
      if (!periodic[a]) continue;
      if (d[a] > Real(0.5) * length[a])
        d[a] -= length[a];
      else if (d[a] < Real(-0.5) * length[a])
        d[a] += length[a];
    }
  }
};

}  // namespace geosph
