// Reorders every particle field by (kind, cell) so that neighbours sit close in memory.
// Kind stays the primary key, so the [wall | fluid] ranges are kept.
// Needs grid.cell_of to be current (build_cell_list); rebuild the cell list afterwards.
#pragma once
#include "core/particles.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

template <int D>
void reorder_by_cell(Particles<D>& P, CellGrid<D>& grid);

// Removes the flagged particles (flag(i) != 0; soil and fluid only, never walls) from [0, n),
// keeping the others in their order, so the [wall | soil | fluid] ranges hold; n and n_soil shrink,
// the capacity stays. Returns the removed soil count (the fluid count is the rest). Rebuild the
// cell lists afterwards.
template <int D>
int remove_particles(Particles<D>& P, const IntView& flag);

}  // namespace geosph
