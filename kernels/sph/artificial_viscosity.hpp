// Monaghan (1992) artificial viscosity, seed 000:
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  c_ij, rho_ij the pair means;
//   dv_i/dt += -sum_j m_j Pi_ij grad_i W_ij.
#pragma once
#include "core/vec.hpp"
#include "sph/sph_params.hpp"

namespace geosph {

// One division: with q = 1 / ((r^2 + eta^2) rho_ij), mu = h vr rho_ij q and 1/rho_ij = (r^2 +
// eta^2) q. Select = true evaluates the term for every pair and selects it by the sign of v_ij .
// r_ij (for flowing water, where that sign is a coin toss: 2D fluid gather 4.98 -> 4.34 ms at 39
// k); false skips receding pairs with a branch (for soil, mostly at rest: 2D soil gather 14.1
// -> 11.3 ms).
template <int D, bool Select = false>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> viscous_acceleration(const SphParams<D>& prm, Real m_j,
                                                        Real c_ij, Real rho_ij, const Vec<D>& v_ij,
                                                        const Vec<D>& r_ij, Real r,
                                                        const Vec<D>& gradW) {
  const Real vr = dot(v_ij, r_ij);
  if (!Select && vr >= Real(0)) return Vec<D>::zero();
  const Real r2e = r * r + prm.eta2;
  const Real q = Real(1) / (r2e * rho_ij);
  const Real mu = prm.kernel.h * vr * rho_ij * q;
  const Real Pi = vr < Real(0) ? mu * (-prm.alpha * c_ij + prm.beta * mu) * r2e * q : Real(0);
  return (-m_j * Pi) * gradW;
}

}  // namespace geosph
