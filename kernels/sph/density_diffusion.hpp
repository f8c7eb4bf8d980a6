// Density diffusion ("delta-SPH") added to the continuity equation, fluid-fluid pairs only:
//   D_i = 2 delta h c0 sum_j (rho_j - rho_i - drho_H) (r_ji . grad_i W_ij) / |r_ij|^2 (m_j / rho_j)
// Molteni & Colagrossi (2009): drho_H = 0. Fourtakas et al. (2019), DualSPHysics' default: drho_H
// is the hydrostatic density difference, which stops the term from diffusing the hydrostatic
// gradient near free surfaces. We use its first-order form drho_H = (p_H,j - p_H,i) / c0^2 with
// p_H,j - p_H,i = rho0 g . (x_j - x_i); the neglected term is O((rho0 g 2h / B)^2) ~ 1e-6.
// With grad_i W_ij = r_ij F(r) (F = dW/dr / r): r_ji . grad_i W_ij = -r^2 F.
#pragma once
#include "core/vec.hpp"
#include "materials/material_tables.hpp"
#include "sph/sph_params.hpp"

namespace geosph {

// Per-particle constants of the term, computed once outside the neighbour loop.
struct DiffusionCoefficients {
  Real scale;        // -2 delta h c0
  Real hydrostatic;  // rho0 / c0^2 for Fourtakas, 0 for Molteni
};

template <int D>
KOKKOS_INLINE_FUNCTION DiffusionCoefficients diffusion_coefficients(const SphParams<D>& prm,
                                                                    const FluidMaterial& f) {
  return {Real(-2) * prm.delta * prm.kernel.h * f.c0,
          prm.diffusion == DensityDiffusion::Fourtakas ? f.rho0 / (f.c0 * f.c0) : Real(0)};
}

// V_j = m_j / rho_j, F = dW/dr / r.
template <int D>
KOKKOS_INLINE_FUNCTION Real density_diffusion_term(const DiffusionCoefficients& k,
                                                   const Vec<D>& gravity, Real rho_i, Real rho_j,
                                                   Real V_j, const Vec<D>& r_ij, Real F) {
  const Real drho = rho_j - rho_i + k.hydrostatic * dot(gravity, r_ij);  // - (p_H,j - p_H,i)/c0^2
  return k.scale * drho * F * V_j;
}

}  // namespace geosph
