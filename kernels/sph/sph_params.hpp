// Parameters shared by the WCSPH pair laws, built on the host from the case.
#pragma once
#include <type_traits>

#include "core/smoothing_kernel.hpp"
#include "core/vec.hpp"

namespace geosph {

enum class DensityDiffusion : int { None = 0, Molteni = 1, Fourtakas = 2 };

template <int D>
struct SphParams {
  SmoothingKernel<D> kernel;
  Vec<D> gravity;
  Real alpha = 0;  // Monaghan artificial viscosity, linear term
  Real beta = 0;   // Monaghan artificial viscosity, quadratic term
  Real eta2 = 0;   // 0.01 h^2, keeps mu_ij finite as r -> 0
  DensityDiffusion diffusion = DensityDiffusion::None;
  bool sieve_walls = false;  // some wall material is a sieve (the water's passes skip those walls)
  Real delta = 0;            // delta-SPH coefficient
  // porous water (2D): the continuity equation's divergence with the moment-matrix correction
  // ([coupling] continuity = "corrected"; sph/fluid_gather.hpp says why)
  bool corrected_continuity = false;
  // soil
  Real dp = 1;  // initial particle spacing (the soil walls' contact distance)
  bool friction_walls =
      false;      // some wall is a Coulomb-friction wall (the soil's friction pass runs)
  Real W_dp = 1;  // W at the initial spacing: f_ij = W(r_ij) / W(dp) (artificial stress)
  bool gradient_correction =
      true;          // velocity gradient with the kernel-gradient correction (Bonet & Lok 1999)
  Real damping = 0;  // 1/s: soil acceleration -= damping v (gravity-ramp initialisation)
  Real dt = 0;       // the step being taken (Coulomb friction at soil walls); 0 at start
};

static_assert(std::is_trivially_copyable<SphParams<2>>::value, "device struct must be POD");

}  // namespace geosph
