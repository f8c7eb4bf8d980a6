// Stress rate of the elasto-plastic soil model, seed 000 ("Model for Soil", after Bui et al. 2008):
//   d sigma / dt = sigma W^T + W sigma                         (Jaumann rotation, W the spin)
//                + 2 G e' + K tr(eps') I                        (Hooke; e' the deviatoric strain
//                rate)
//                - lambda' [3 alpha_psi K I + (G / sqrt(J2)) s]  (non-associated plastic flow)
//   lambda' = [3 alpha_phi K tr(eps') + (G / sqrt(J2)) s : eps'] / (9 alpha_phi alpha_psi K + G)
// on the yield surface (f >= 0) when loading (lambda' > 0), else 0. The velocity gradient
// L_ab = dv_a / dx_b gives eps' = (L + L^T)/2 and W = (L - L^T)/2.
// Status: unit-tested (objectivity, confined elasticity, plastic consistency); the SPH gather that
// builds L from neighbours and the time integration of sigma are issue 3's work.
#pragma once
#include <type_traits>

#include "soil/drucker_prager.hpp"
#include "soil/stress.hpp"

namespace geosph {

struct VelocityGradient {
  Real L[3][3];  // L[a][b] = d v_a / d x_b; plane strain: row and column 2 are zero

  KOKKOS_INLINE_FUNCTION SymTensor strain_rate() const {
    return {L[0][0],
            L[1][1],
            L[2][2],
            Real(0.5) * (L[0][1] + L[1][0]),
            Real(0.5) * (L[0][2] + L[2][0]),
            Real(0.5) * (L[1][2] + L[2][1])};
  }
  // spin W_ab = (L_ab - L_ba) / 2, stored as (W_xy, W_xz, W_yz)
  KOKKOS_INLINE_FUNCTION void spin(Real& wxy, Real& wxz, Real& wyz) const {
    wxy = Real(0.5) * (L[0][1] - L[1][0]);
    wxz = Real(0.5) * (L[0][2] - L[2][0]);
    wyz = Real(0.5) * (L[1][2] - L[2][1]);
  }
};

struct ElasticModuli {
  Real K, G;  // bulk and shear modulus, K = E / (3 (1 - 2 nu)), G = E / (2 (1 + nu))
  static ElasticModuli from_young(double E, double nu) {
    return {Real(E / (3 * (1 - 2 * nu))), Real(E / (2 * (1 + nu)))};
  }
};

// Plastic multiplier lambda' (>= 0) of the state s under strain rate eps.
KOKKOS_INLINE_FUNCTION Real plastic_multiplier(const SymTensor& s, const SymTensor& eps,
                                               const ElasticModuli& el, const DruckerPrager& dp) {
  const Real q = math::sqrt(s.J2());
  // "on the yield surface" up to rounding of the return mapping
  const Real tol = Real(64) * real_epsilon * (q + math::fabs(s.trace()) + dp.k_c);
  if (!(q > Real(0)) || dp.yield(s) < -tol) return 0;
  const SymTensor d = s.deviator();
  const Real s_eps = d.xx * eps.xx + d.yy * eps.yy + d.zz * eps.zz +
                     Real(2) * (d.xy * eps.xy + d.xz * eps.xz + d.yz * eps.yz);
  const Real lambda = (Real(3) * dp.alpha_phi * el.K * eps.trace() + el.G / q * s_eps) /
                      (Real(9) * dp.alpha_phi * dp.alpha_psi * el.K + el.G);
  return lambda > Real(0) ? lambda : Real(0);
}

// The rate with the plastic multiplier lam = plastic_multiplier(s, grad.strain_rate(), el, dp)
// given (a caller that also needs it computes it once).
KOKKOS_FORCEINLINE_FUNCTION SymTensor jaumann_stress_rate(const SymTensor& s,
                                                          const VelocityGradient& grad,
                                                          const ElasticModuli& el,
                                                          const DruckerPrager& dp, Real lam) {
  const SymTensor eps = grad.strain_rate();
  Real wxy, wxz, wyz;
  grad.spin(wxy, wxz, wyz);
  // W sigma - sigma W (W antisymmetric): full 3x3 products written out
  const Real W[3][3] = {{0, wxy, wxz}, {-wxy, 0, wyz}, {-wxz, -wyz, 0}};
  Real rot[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Real r = 0;
      for (int g = 0; g < 3; ++g) r += W[a][g] * s.component(g, b) - s.component(a, g) * W[g][b];
      rot[a][b] = r;
    }
  const Real tr = eps.trace(), third = tr / Real(3);
  const SymTensor d = s.deviator();
  const Real q = math::sqrt(s.J2());
  const Real pv = lam * Real(3) * dp.alpha_psi * el.K;     // volumetric plastic part
  const Real pd = q > Real(0) ? lam * el.G / q : Real(0);  // deviatoric plastic part
  SymTensor r;
  r.xx = rot[0][0] + Real(2) * el.G * (eps.xx - third) + el.K * tr - pv - pd * d.xx;
  r.yy = rot[1][1] + Real(2) * el.G * (eps.yy - third) + el.K * tr - pv - pd * d.yy;
  r.zz = rot[2][2] + Real(2) * el.G * (eps.zz - third) + el.K * tr - pv - pd * d.zz;
  r.xy = rot[0][1] + Real(2) * el.G * eps.xy - pd * d.xy;
  r.xz = rot[0][2] + Real(2) * el.G * eps.xz - pd * d.xz;
  r.yz = rot[1][2] + Real(2) * el.G * eps.yz - pd * d.yz;
  return r;
}

KOKKOS_INLINE_FUNCTION SymTensor jaumann_stress_rate(const SymTensor& s,
                                                     const VelocityGradient& grad,
                                                     const ElasticModuli& el,
                                                     const DruckerPrager& dp) {
  return jaumann_stress_rate(s, grad, el, dp, plastic_multiplier(s, grad.strain_rate(), el, dp));
}

}  // namespace geosph
