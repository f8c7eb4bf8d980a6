// Reorders every particle field by (kind, cell) so that neighbours sit close in memory.
// Kind stays the primary key, so the [wall | fluid] ranges are kept.
// Needs grid.cell_of to be current (build_cell_list); rebuild the cell list afterwards.
#pragma once
#include "core/particles.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

template <int D>
void reorder_by_cell(Particles<D>& P, CellGrid<D>& grid);

}  // namespace geosph
