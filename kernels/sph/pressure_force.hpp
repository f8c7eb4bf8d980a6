// Pressure gradient in the momentum equation, seed 000's symmetric form with sigma = -p I:
//   dv_i/dt += -sum_j m_j (p_i + p_j) / (rho_i rho_j) grad_i W_ij
// Antisymmetric in i, j, so pairwise forces cancel and momentum is conserved.
#pragma once
#include "core/vec.hpp"

namespace geosph {

// inv_rho_i_rho_j = 1 / (rho_i rho_j), formed by the caller from per-particle inverses.
template <int D>
KOKKOS_INLINE_FUNCTION Vec<D> pressure_acceleration(Real m_j, Real p_i, Real p_j,
                                                    Real inv_rho_i_rho_j, const Vec<D>& gradW) {
  return (-m_j * (p_i + p_j) * inv_rho_i_rho_j) * gradW;
}

}  // namespace geosph
