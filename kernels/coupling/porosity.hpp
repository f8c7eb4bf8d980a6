// Porosity pass of the soil-water mixture (seed 003 eq 3), over soil and water particles, a gather
// over the coupling grid (support 2 h_n) with coincident particles included:
//   n_i = clamp(1 - sum_a V_s,a W(x_i - x_a, h_n) / F_i, n_min, 1),
// V_s,a = m_a / rho_grain over carriers a (a carrier counts itself): the solid fraction of the
// filled part of the support, F_i = min(open, max(sum_soil m/rho W, sum_water m/rho W)), with
// open = 1 - sum_w V_w W outside the walls (V_w their geometric volume; a wall is not pore space).
// Inside soil, or where water covers it, F = open (a saturated soil keeps its porosity down to a
// wall). Where both soil and water end at air (a
// water table at the ground surface) F is what they fill, so the top rows keep their porosity
// and their water fill (against `open` they read too porous and took too much pore water at the
// start); F >= the particle's own W(0) V, so n stays continuous as soil comes into reach.
// Water then takes its pressure from the equation of state on its true density rho~ / n
// (rho~ = n rho_w is what the continuity equation carries). At soil particles it also gives `wet`,
// the water's fill of the same part: sum_water V_j W / F, at most 1 (1 under water, beside a wall
// and at a saturated surface too; 0 dry). Inside soil it depends on where the water is, not on the
// soil's own arrangement: a fill measured against the carriers' kernel sum alone (clamped at 1)
// made the buoyancy of a carrier in a locally dense patch smaller, which sank it further, and a
// submerged column went unstable (README, saturated soil); F = open there keeps it as it was.
// wet_only: only the soil's `wet` (a restart's wall extrapolation: porosity and pressure are
// state). The soil gathers over `grid` (every particle); the water over `solid_grid`, the same
// cells holding walls and soil only (storage order puts them first), and only where soil is in
// reach but does not fill the open support (near a soil surface) scans `grid` again for the water's
// own sum: water far from the soil then scans empty cells once, and the sums keep a fixed order.
#pragma once
#include "core/field_set.hpp"
#include "coupling/coupling_params.hpp"
#include "materials/material_tables.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

// The fields each pass reads and writes (src/sim/passes.hpp lists them in the step's order).
inline constexpr Access porosity_access{
    pf::x | pf::m | pf::rho | pf::p | pf::mat | pf::kind | pf::porosity,
    pf::porosity | pf::wet | pf::p};
inline constexpr Access fill_pores_access{
    pf::x | pf::m | pf::rho | pf::p | pf::mat | pf::kind | pf::porosity,
    pf::m | pf::rho | pf::porosity | pf::wet | pf::p};

template <int D>
void compute_porosity(const Particles<D>& P, const CellGrid<D>& grid, const CellGrid<D>& solid_grid,
                      const SoilTable& soils, const FluidTable& fluids, const WallTable& walls,
                      const CouplingParams<D>& cp, bool wet_only = false);

// The box of the soil's positions into cp.soil_lo / soil_hi (an empty box without soil), which
// lets water with no soil in reach skip the porosity and interaction scans (same sums).
template <int D>
void find_soil_box(const Particles<D>& P, CouplingParams<D>& cp);

// Fresh start: water placed in the soil fills its pores, rho~ = n rho_w(p) and m = rho~ volume, so
// the volume a particle stands for, m / rho~, is the lattice's dp^D at every depth (a mass from the
// reference density leaves it, and the water's pressure gradient, short by p / K: the soil then
// carries the difference); n from compute_porosity. Water away from soil (n = 1) is unchanged.
template <int D>
void fill_pores_with_water(const Particles<D>& P, Real volume);

}  // namespace geosph
