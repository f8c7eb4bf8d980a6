// Soil momentum, seed 000 (Bui et al. 2008 eq. for D v / D t), the stress and artificial-stress
// part of one neighbour j:
//   dv_i/dt += m_j [ (sigma_i + sigma_j) / (rho_i rho_j) + f_ij^n (R_i + R_j) ] . grad_i W_ij
// with f_ij = W(r_ij) / W(dp) (Gray, Monaghan & Swift 2001). The viscous term -m_j Pi_ij grad W
// is the fluid's (sph/artificial_viscosity.hpp); gravity is added once per particle.
#pragma once
#include "core/compat.hpp"
#include "core/vec.hpp"
#include "soil/stress.hpp"

namespace geosph {

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> stress_acceleration(Real m_over_rho_ij,
                                                       const SymTensor& sigma_sum,
                                                       const Vec<D>& gradW) {
  return m_over_rho_ij * apply<D>(sigma_sum, gradW);
}

// f_ij^n (R_i + R_j) . grad W m_j; zero (and no pow) when neither particle is in tension.
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> artificial_stress_acceleration(Real m_j, const SymTensor& R_sum,
                                                                  Real f_ij, Real n,
                                                                  const Vec<D>& gradW) {
  const Real fn = math::pow(f_ij, n);
  return (m_j * fn) * apply<D>(R_sum, gradW);
}

}  // namespace geosph
