// Device-side material tables: small POD structs indexed by a particle's `mat`.
// Host code parses and validates the case and derives these constants; kernels only read them.
#pragma once
#include <Kokkos_Core.hpp>
#include <type_traits>

#include "core/real.hpp"

namespace geosph {

// Weakly-compressible fluid with the Tait equation of state (seed 000).
struct FluidMaterial {
  Real rho0;   // reference density
  Real c0;     // reference speed of sound
  Real gamma;  // Tait exponent (7 for water)
  Real B;      // c0^2 rho0 / gamma
  int gamma_int;  // gamma when it is a whole number (7 for water), else 0: a fast exact power
};

enum class WallSlip : int { NoSlip = 0, FreeSlip = 1 };

// Dummy-particle wall (Adami et al. 2012).
struct WallMaterial {
  WallSlip slip;
  int fluid;  // fluid material whose equation of state turns wall pressure into wall density
};

static_assert(std::is_trivially_copyable<FluidMaterial>::value, "device struct must be POD");
static_assert(std::is_trivially_copyable<WallMaterial>::value, "device struct must be POD");

using FluidTable = Kokkos::View<FluidMaterial*>;
using WallTable = Kokkos::View<WallMaterial*>;

}  // namespace geosph
