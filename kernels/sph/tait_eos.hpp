// Tait equation of state, seed 000: p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma,
// and its inverse rho = rho0 (1 + p/B)^(1/gamma).
#pragma once
#include "core/compat.hpp"
#include "materials/material_tables.hpp"

namespace geosph {

// x^n for a whole n >= 1 by repeated squaring (pow() costs ~10x more and is on every step).
KOKKOS_INLINE_FUNCTION Real integer_power(Real x, int n) {
  Real r = 1;
  while (n > 0) {
    if (n & 1) r *= x;
    x *= x;
    n >>= 1;
  }
  return r;
}

KOKKOS_INLINE_FUNCTION Real tait_pressure(const FluidMaterial& f, Real rho) {
  const Real ratio = rho / f.rho0;
  const Real power =
      f.gamma_int > 0 ? integer_power(ratio, f.gamma_int) : math::pow(ratio, f.gamma);
  return f.B * (power - Real(1));
}

KOKKOS_INLINE_FUNCTION Real tait_density(const FluidMaterial& f, Real p) {
  return f.rho0 * math::pow(Real(1) + p / f.B, Real(1) / f.gamma);
}

}  // namespace geosph
