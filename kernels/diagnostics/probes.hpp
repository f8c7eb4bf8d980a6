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

// Largest coordinate `axis` of any fluid particle (the surge front for axis 0); -inf if none.
template <int D>
Real fluid_max_coordinate(const Particles<D>& P, int axis);

// Free-surface elevation at horizontal position `at` (axis 0): the highest fluid particle whose
// horizontal distance is below `half_width`, plus half a spacing `top_offset`; -inf if none.
template <int D>
Real surface_elevation(const Particles<D>& P, Real at, Real half_width, Real top_offset);

}  // namespace geosph
