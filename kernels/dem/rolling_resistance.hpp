// Rolling resistance (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206: types A and C).
// w_roll is the relative rolling angular velocity (omega_a - omega_b without its twist along n);
// the moment is capped at mu_r R F_n with R the effective radius, mu_r dimensionless.
//   type A (constant torque): M = -mu_r R |F_n| w_roll / |w_roll|.
//   type C (EPSD): a spring k_r = 2.25 S mu_r^2 R^2 (S the normal tangent stiffness) on the
//   relative rotation, history turned into the tangent plane like the tangential one, capped at
//   the same limit, plus a dashpot 2 eta_r sqrt(I_r k_r) while below it.
// Returns the moment on the first body (the second takes its negative).
#pragma once
#include "core/compat.hpp"
#include "dem/contact_law.hpp"
#include "dem/vec3.hpp"

namespace geosph {

KOKKOS_FORCEINLINE_FUNCTION Vec3 rolling_moment(const ContactLaw& law, Vec3& Mr, const Vec3& n,
                                                const Vec3& w_roll, Real Fn, Real S, Real R,
                                                Real Ir, Real dt) {
  const Real cap = law.mu_r * R * math::fabs(Fn);
  if (law.rolling == RollingModel::ConstantTorque) {
    const Real w2 = dot(w_roll, w_roll);
    return w2 > Real(0) ? (-cap / math::sqrt(w2)) * w_roll : Vec3::zero();
  }
  if (law.rolling == RollingModel::Epsd) {
    const Real kr = Real(2.25) * S * law.mu_r * law.mu_r * R * R;
    Mr = rotate_into_plane(Mr, n) - (kr * dt) * w_roll;
    const Real m2 = dot(Mr, Mr);
    if (m2 > cap * cap) {  // fully mobilised: plastic rolling, no damping
      Mr = (cap / math::sqrt(m2)) * Mr;
      return Mr;
    }
    return Mr - (Real(2) * law.eta_r * math::sqrt(Ir * kr)) * w_roll;
  }
  Mr = Vec3::zero();
  return Vec3::zero();
}

}  // namespace geosph
