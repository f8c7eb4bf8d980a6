// Tangential contact force: an incremental spring on the tangential displacement xi with a
// Coulomb cap (Cundall & Strack 1979), linear (kt) or Mindlin's no-slip stiffness 8 G* a
// (Mindlin 1949; a = sqrt(R delta)) multiplied into the whole displacement, as LIGGGHTS's
// `tangential history` does. xi is first turned into the current tangent plane (length kept),
// then grows by vt dt. While sticking the dashpot adds -gamma_t vt; when |kt xi| exceeds
// mu |F_n| the contact slides at mu |F_n| and xi is shortened to match.
#pragma once
#include "core/compat.hpp"
#include "dem/contact_law.hpp"
#include "dem/vec3.hpp"

namespace geosph {

// xi: displacement history (in, out); n: unit normal; vt: tangential relative velocity of the
// first body's surface against the second's; Fn: total normal force; root: sqrt(R delta) (Hertz);
// m: effective mass. Returns the tangential force on the first body.
KOKKOS_INLINE_FUNCTION Vec3 tangential_force(const ContactLaw& law, Vec3& xi, const Vec3& n,
                                             const Vec3& vt, Real Fn, Real root, Real m, Real dt) {
  if (law.tangential == TangentialModel::None) {
    xi = Vec3::zero();
    return Vec3::zero();
  }
  xi = rotate_into_plane(xi, n) + dt * vt;
  Real kt, gamma;
  if (law.normal == NormalModel::Hertz) {
    kt = Real(8) * law.G_star * root;
    gamma = Real(1.8257418583505538) * law.beta_t * math::sqrt(kt * m);  // 2 sqrt(5/6)
  } else {
    kt = law.kt;
    gamma = Real(2) * law.beta_t * math::sqrt(kt * m);
  }
  const Vec3 spring = (-kt) * xi;
  const Real cap = law.mu * math::fabs(Fn);
  const Real s2 = dot(spring, spring);
  if (s2 > cap * cap) {  // sliding: the spring force is cut back to the Coulomb limit
    const Real ratio = cap / math::sqrt(s2);
    xi = ratio * xi;
    return ratio * spring;
  }
  return spring - gamma * vt;
}

}  // namespace geosph
