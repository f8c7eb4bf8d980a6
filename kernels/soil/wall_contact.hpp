// Normal contact between a soil particle and a wall particle, independent of the soil's stress.
// The stress-mirroring wall (boundary/adami_wall.cpp) carries a continuum's weight through the
// stress the soil and the wall share, but it gives a particle with little or no stress -- a grain
// cut to the apex at the toe, a loose grain with no soil neighbour -- only the wall's hydrostatic
// half of the support, so such particles sank through the floor (1.7 dp by t = 1.5 s in the
// collapse, and still sinking). This is a linear spring-dashpot on the pair's distance, acting
// only when a soil particle comes closer to a wall particle than r_c = 0.9 dp (at rest the first
// soil row sits dp from the top wall row, so a resting continuum does not feel it):
//   a_i += [omega^2 (r_c - r) - 2 zeta omega v_ij . e] e,   e = (x_i - x_j) / r,
// with omega = c_p / dp (as stiff as the soil's own P-wave over one spacing, so the elastic time
// step keeps it stable) and zeta = 0.5; the bracket is clamped at zero so the contact never pulls.
#pragma once
#include "core/compat.hpp"
#include "core/vec.hpp"

namespace geosph {

struct WallContact {
  static constexpr Real reach = Real(0.9);  // r_c / dp
  static constexpr Real zeta = Real(0.5);   // damping ratio of the normal contact
};

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> wall_contact_acceleration(Real dp, Real c_p, const Vec<D>& r_ij,
                                                             Real r, const Vec<D>& v_ij) {
  const Real rc = WallContact::reach * dp;
  if (!(r < rc) || !(r > Real(0))) return Vec<D>::zero();
  const Real omega = c_p / dp;
  const Real inv_r = Real(1) / r;
  const Real vn = dot(v_ij, r_ij) * inv_r;
  const Real an =
      math::max(omega * omega * (rc - r) - Real(2) * WallContact::zeta * omega * vn, Real(0));
  return (an * inv_r) * r_ij;
}

}  // namespace geosph
