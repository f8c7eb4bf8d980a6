#include "neighbour/reorder.hpp"

#include <string>
#include <utility>

namespace geosph {
namespace detail {

// One functor per view rank: nvcc refuses an extended lambda that first captures inside
// `if constexpr`.
template <class V, int Rank = int(V::rank)>
struct Permute;

template <class V>
struct Permute<V, 1> {
  V out, in;
  IntView order;
  KOKKOS_INLINE_FUNCTION void operator()(int k) const { out(k) = in(order(k)); }
};

template <class V>
struct Permute<V, 2> {
  V out, in;
  IntView order;
  KOKKOS_INLINE_FUNCTION void operator()(int k) const {
    const int src = order(k);
    for (int d = 0; d < int(in.extent(1)); ++d) out(k, d) = in(src, d);
  }
};

// field[0, n) = field(order(k)), written into the spare view of the field's shape, which then
// takes the field's place: the old field becomes the spare for the next field of that shape. One
// spare per shape, allocated once (and again only when the capacity grows); a copy back instead
// of the swap made the 40 k reorder slower than allocating (2.84 against 2.34 ms). Views keep the
// label they were allocated with, so after a reorder a label may name another field's storage.
template <class V>
void permute_through(V& field, const IntView& order, int n, V& spare) {
  if (spare.extent(0) != field.extent(0))
    spare =
        V(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string("geosph::reorder::spare")),
          field.layout());
  Kokkos::parallel_for("geosph::neighbour::permute", Kokkos::RangePolicy<>(0, n),
                       Permute<V>{spare, field, order});
  std::swap(field, spare);
}

template <int D>
IntView& scratch_for(ReorderScratch<D>& s, IntView&) {
  return s.ints;
}
template <int D>
ScalarView& scratch_for(ReorderScratch<D>& s, ScalarView&) {
  return s.scalars;
}
template <int D>
VectorView<D>& scratch_for(ReorderScratch<D>& s, VectorView<D>&) {
  return s.vectors;
}
template <int D>
TensorView& scratch_for(ReorderScratch<D>& s, TensorView&) {
  return s.tensors;
}

template <class V>
void permute(V& field, const IntView& order, int n) {
  V out(Kokkos::view_alloc(Kokkos::WithoutInitializing, field.label()), field.layout());
  Kokkos::parallel_for("geosph::neighbour::permute", Kokkos::RangePolicy<>(0, n),
                       Permute<V>{out, field, order});
  field = out;
}

}  // namespace detail

template <int D>
void reorder_by_cell(Particles<D>& P, CellGrid<D>& grid, ReorderScratch<D>& scratch) {
  const int n = P.n;
  if (n == 0) return;
  if (int(scratch.order.extent(0)) < n)
    scratch.order = IntView(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string("geosph::reorder::order")), n);
  // The cell list already orders the particles by cell (ascending index inside a cell); a stable
  // partition of that order by kind gives the (kind, cell, index) order and keeps the
  // [wall | soil | fluid] ranges. Three scans over the particles, where a counting sort on
  // kind * ncells + cell scanned three bins per cell (2D dam break, 40 k, with the cell list: 2.84
  // -> 1.37 ms).
  auto sorted = grid.sorted;
  auto kind = P.kind;
  auto order = scratch.order;
  const int base[3] = {0, P.n_wall, P.n_wall + P.n_soil};
  for (int k = 0; k < 3; ++k) {
    const int b = base[k];
    Kokkos::parallel_scan(
        "geosph::neighbour::reorder_partition", Kokkos::RangePolicy<>(0, n),
        KOKKOS_LAMBDA(int s, int& running, bool final) {
          const int i = sorted(s);
          const bool mine = kind(i) == k;
          if (final && mine) order(b + running) = i;
          running += mine ? 1 : 0;
        });
  }
  P.for_each_field([&](const char*, auto& view, FieldIo) {
    detail::permute_through(view, order, n, detail::scratch_for<D>(scratch, view));
  });
}

template <int D>
int remove_particles(Particles<D>& P, const IntView& flag) {
  const int n = P.n, soil_end = P.soil_end();
  if (n == 0) return 0;
  // stable compaction: kept particles first in their order, the removed after them
  IntView kept_before("geosph::remove::kept_before", n), order("geosph::remove::order", n);
  int kept = 0;
  Kokkos::parallel_scan(
      "geosph::neighbour::remove_scan", Kokkos::RangePolicy<>(0, n),
      KOKKOS_LAMBDA(int i, int& running, bool final) {
        if (final) kept_before(i) = running;
        running += flag(i) ? 0 : 1;
      },
      kept);
  int soil_removed = 0;
  Kokkos::parallel_reduce(
      "geosph::neighbour::remove_soil_count", Kokkos::RangePolicy<>(P.soil_begin(), soil_end),
      KOKKOS_LAMBDA(int i, int& c) { c += flag(i) ? 1 : 0; }, soil_removed);
  Kokkos::parallel_for(
      "geosph::neighbour::remove_order", Kokkos::RangePolicy<>(0, n), KOKKOS_LAMBDA(int i) {
        const int k = kept_before(i);
        order(flag(i) ? kept + (i - k) : k) = i;
      });
  P.for_each_field([&](const char*, auto& view, FieldIo) { detail::permute(view, order, n); });
  P.n = kept;
  P.n_soil -= soil_removed;
  return soil_removed;
}

template void reorder_by_cell<2>(Particles<2>&, CellGrid<2>&, ReorderScratch<2>&);
template void reorder_by_cell<3>(Particles<3>&, CellGrid<3>&, ReorderScratch<3>&);
template int remove_particles<2>(Particles<2>&, const IntView&);
template int remove_particles<3>(Particles<3>&, const IntView&);

}  // namespace geosph
