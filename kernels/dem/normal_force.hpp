// Normal contact force: linear spring-dashpot or Hertz (Hertz 1882; Johnson 1985, eq. 4.23) with
// the restitution-based dashpot of Tsuji et al. (1992) as LIGGGHTS applies it.
// delta is the overlap (> 0), vn the approach speed (> 0 closing), R and m the effective radius
// and mass. Returns the total normal force (repulsive positive; the dashpot may make it pull
// unless the law clips it) and the tangent stiffness S = dF_el/d delta (used by EPSD rolling).
#pragma once
#include "core/compat.hpp"
#include "dem/contact_law.hpp"

namespace geosph {

struct NormalForce {
  Real F;   // total normal force on the pair, along the line of centres
  Real S;   // tangent stiffness of the elastic part
  Real Sm;  // sqrt(S m): the dashpots scale with it (the tangential one by sqrt(kt/S))
};

KOKKOS_FORCEINLINE_FUNCTION NormalForce normal_force(const ContactLaw& law, Real delta, Real vn,
                                                     Real R, Real m) {
  NormalForce r;
  Real Fel, gamma;
  if (law.normal == NormalModel::Hertz) {
    const Real a = math::sqrt(R * delta);
    r.S = Real(2) * law.E_star * a;
    Fel = Real(4) / Real(3) * law.E_star * a * delta;
    r.Sm = math::sqrt(r.S * m);
    gamma = Real(1.8257418583505538) * law.beta_n * r.Sm;  // 2 sqrt(5/6)
  } else {
    r.S = law.kn;
    Fel = law.kn * delta;
    r.Sm = math::sqrt(law.kn * m);
    gamma = Real(2) * law.beta_n * r.Sm;
  }
  r.F = Fel + gamma * vn;
  if (law.clip && r.F < Real(0)) r.F = Real(0);
  return r;
}

}  // namespace geosph
