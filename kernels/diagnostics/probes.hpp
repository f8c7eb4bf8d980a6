// Measurements the case asks for, evaluated on device, returned as a few host scalars.
#pragma once
#include "core/particles.hpp"
#include "core/smoothing_kernel.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

// Shepard-normalised SPH interpolation of fluid pressure at each point:
//   p(x) = sum_f p_f W(x - x_f) V_f / sum_f W(x - x_f) V_f,  V_f = m_f / rho_f; 0 where no fluid.
template <int D>
void probe_pressure(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                    const VectorView<D>& points, const ScalarView& out);

// Shepard-normalised interpolation of one soil stress component (0..5: xx yy zz xy xz yz) at
// each point, over soil particles; 0 where no soil.
template <int D>
void probe_stress(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                  const VectorView<D>& points, const IntView& components, const ScalarView& out);

// Largest coordinate `axis` of any particle in [begin, end) (the surge front, the soil runout);
// -inf if none.
template <int D>
Real max_coordinate(const Particles<D>& P, int begin, int end, int axis);

// As max_coordinate over the soil, counting only particles in the bulk: those whose kernel is at
// least `min_fill` full of soil (Shepard sum sum_j V_j W_ij; ~1 inside, ~0.5 at a free surface,
// less for particles strayed ahead of a deposit).
template <int D>
Real max_coordinate_bulk(const Particles<D>& P, const CellGrid<D>& grid,
                         const SmoothingKernel<D>& W, int axis, Real min_fill);

// Front of the soil deposit along `axis` (a horizontal axis) at a thickness measured in metres:
// where the deposit's thickness falls through `min_thickness` for the last time within the soil,
// the thickness being the soil volume sum m / rho averaged along the axis with triangular weights
// of half-height width `window`, divided by `across` (1 in 2D: per unit depth; in 3D the soil's
// width across the flow); diagnostics/thickness_front.hpp has the definition. A length, not a count
// of particles, so the front converges with dp where the `min_fill` front (about two particle rows
// thick) walks out along a thin tail, and it moves continuously with the particles. -inf where the
// deposit is nowhere that thick. The average is not wrapped on a periodic axis.
template <int D>
Real deposit_front(const Particles<D>& P, const CellGrid<D>& grid, int axis, Real min_thickness,
                   Real window, Real across);

// Kinetic energy of the soil particles in the bulk (as above).
template <int D>
Real kinetic_energy_bulk(const Particles<D>& P, const CellGrid<D>& grid,
                         const SmoothingKernel<D>& W, Real min_fill);

// Kinetic energy sum m v^2 / 2 and volume sum m / rho over [begin, end).
template <int D>
Real kinetic_energy(const Particles<D>& P, int begin, int end);
template <int D>
Real particle_volume(const Particles<D>& P, int begin, int end);

// Mean displacement x - X along `axis` (minimum image on periodic axes) of the soil particles of
// `material` (-1: any) whose reference position X lies in [lo, hi] on every axis; `count` gets
// how many there are (the mean is 0 where none).
template <int D>
Real mean_displacement(const Particles<D>& P, const CellGrid<D>& grid, int material, const Real* lo,
                       const Real* hi, int axis, int& count);

// Free-surface elevation at horizontal position `at` (axis 0): the highest fluid particle whose
// horizontal distance is below `half_width`, plus half a spacing `top_offset`; -inf if none.
template <int D>
Real surface_elevation(const Particles<D>& P, Real at, Real half_width, Real top_offset);

// Wave gauge: the free surface's height on the vertical line through `at` (its first D - 1
// coordinates), where the water's kernel fill sum_j V_j W(x - x_j) (fluid particles) falls through
// 1/2 -- a flat surface's level, dp / 2 above its top particles -- sampled every `step` from z_lo
// to z_hi and interpolated linearly between samples; the highest such crossing, -inf where none.
template <int D>
Real gauge_surface(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                   const Real* at, Real z_lo, Real z_hi, Real step);

}  // namespace geosph
