// Constants of the soil-water coupling passes (coupling/), built on the host from [coupling].
#pragma once
#include <type_traits>

#include "core/smoothing_kernel.hpp"
#include "core/vec.hpp"
#include "coupling/drag_laws.hpp"

namespace geosph {

enum class InteractionModel : int { Mixture = 0, Seed003Eq8 = 1 };
enum class DragStepping : int { Auto = 0, Explicit = 1, Implicit = 2 };

template <int D>
struct CouplingParams {
  SmoothingKernel<D> porosity_kernel;  // h_n = h_ratio x the SPH h: the porosity field
  SmoothingKernel<D> kernel;  // the SPH h: interpolation at carriers and spreading to water
  Vec<D> gravity;             // (seed003_eq8's hydrostatic buoyancy)
  InteractionModel model = InteractionModel::Mixture;
  DragModel drag = DragModel::Ergun;
  DragStepping stepping = DragStepping::Auto;
  bool corrected_gradient =
      false;  // grad p at carriers: kernel-corrected, else the water's operator
  Real min_porosity = Real(0.2);
  Real mu = Real(1e-3);     // pore water's dynamic viscosity
  Real rho_w = Real(1000);  // pore water's reference density
  Real dt = 0;              // the step being taken (point-implicit drag); 0 at start
  // The box of every soil particle's position at this evaluation (find_soil_box; empty: lo > hi):
  // water beyond it by a support along an axis has no soil in reach, and skips its scans.
  Vec<D> soil_lo, soil_hi;
};

// Whether x lies farther than `reach` beyond the soil's box along a non-periodic axis: no soil
// particle is then within reach of it (the margin covers the rounding of the bounds).
template <int D>
KOKKOS_INLINE_FUNCTION bool beyond_soil(const CouplingParams<D>& cp, const int (&periodic)[D],
                                        const Vec<D>& x, Real reach) {
  const Real R = reach * Real(1.001);
  for (int a = 0; a < D; ++a)
    if (!periodic[a] && (x[a] < cp.soil_lo[a] - R || x[a] > cp.soil_hi[a] + R)) return true;
  return false;
}

static_assert(std::is_trivially_copyable<CouplingParams<2>>::value, "device struct must be POD");

}  // namespace geosph
