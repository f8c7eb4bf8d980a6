// Tait equation of state, seed 000: p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma,
// and its inverse rho = rho0 (1 + p/B)^(1/gamma).
#pragma once
#include "core/compat.hpp"
#include "core/materials.hpp"

namespace geosph {

KOKKOS_INLINE_FUNCTION Real tait_pressure(const FluidMaterial& f, Real rho) {
  return f.B * (math::pow(rho / f.rho0, f.gamma) - Real(1));
}

KOKKOS_INLINE_FUNCTION Real tait_density(const FluidMaterial& f, Real p) {
  return f.rho0 * math::pow(Real(1) + p / f.B, Real(1) / f.gamma);
}

}  // namespace geosph
