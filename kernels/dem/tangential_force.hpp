// Tangential contact force: an incremental spring on the tangential displacement xi with a
// Coulomb cap (Cundall & Strack 1979), linear (kt) or Mindlin's no-slip stiffness 8 G* a
// (Mindlin 1949; a = sqrt(R delta)) multiplied into the whole displacement, as LIGGGHTS's
// `tangential history` does. xi is first turned into the current tangent plane (length kept),
// then grows by vt dt. While sticking the dashpot adds -gamma_t vt; when |kt xi| exceeds
// mu |F_n| the contact slides at mu |F_n| and xi is shortened to match.
#pragma once
#include "core/compat.hpp"
#include "dem/contact_law.hpp"
#include "dem/normal_force.hpp"
#include "dem/vec3.hpp"

namespace geosph {

// xi: displacement history (in, out); n: unit normal; vt: tangential relative velocity of the
// first body's surface against the second's; N: the normal force of this contact (its total, its
// tangent stiffness S and sqrt(S m*)). Returns the tangential force on the first body.
KOKKOS_FORCEINLINE_FUNCTION Vec3 tangential_force(const ContactLaw& law, Vec3& xi, const Vec3& n,
                                                  const Vec3& vt, const NormalForce& N, Real dt) {
  if (law.tangential == TangentialModel::None) {
    xi = Vec3::zero();
    return Vec3::zero();
  }
  xi = rotate_into_plane(xi, n) + dt * vt;
  // kt = 8 G* a = (4 G*/E*) S for Mindlin, kt = (kt/kn) kn linear: sqrt(kt m) = sqrt(kt/S) sqrt(S
  // m)
  const Real kt = law.kt_over_S * N.S;
  const Real gamma = (law.normal == NormalModel::Hertz ? Real(1.8257418583505538) : Real(2)) *
                     law.beta_t * law.sqrt_kt_over_S * N.Sm;  // 2 sqrt(5/6) for Hertz
  const Vec3 spring = (-kt) * xi;
  const Real cap = law.mu * math::fabs(N.F);
  const Real s2 = dot(spring, spring);
  if (s2 > cap * cap) {  // sliding: the spring force is cut back to the Coulomb limit
    const Real ratio = cap / math::sqrt(s2);
    xi = ratio * xi;
    return ratio * spring;
  }
  return spring - gamma * vt;
}

}  // namespace geosph
