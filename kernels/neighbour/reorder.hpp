// Reorders every particle field by (kind, cell) so that neighbours sit close in memory.
// Kind stays the primary key, so the [wall | fluid] ranges are kept.
// Needs grid's cell list to be current for [0, n) (build_cell_list); rebuild it afterwards.
#pragma once
#include "core/particles.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

// Scratch the reordering keeps between calls, so a run's periodic reorders allocate nothing
// after the first: the new order, and one spare field of each shape to permute into (it trades
// places with the field it received).
template <int D>
struct ReorderScratch {
  IntView order, ints;
  ScalarView scalars;
  VectorView<D> vectors;
  TensorView tensors;
};

template <int D>
void reorder_by_cell(Particles<D>& P, CellGrid<D>& grid, ReorderScratch<D>& scratch);

// Removes the flagged particles (flag(i) != 0; soil and fluid only, never walls) from [0, n),
// keeping the others in their order, so the [wall | soil | fluid] ranges hold; n and n_soil shrink,
// the capacity stays. Returns the removed soil count (the fluid count is the rest). Rebuild the
// cell lists afterwards.
template <int D>
int remove_particles(Particles<D>& P, const IntView& flag);

}  // namespace geosph
