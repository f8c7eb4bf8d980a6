#include "neighbour/reorder.hpp"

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

template <class V>
void permute(V& field, const IntView& order, int n) {
  V out(Kokkos::view_alloc(Kokkos::WithoutInitializing, field.label()), field.layout());
  Kokkos::parallel_for("geosph::neighbour::permute", Kokkos::RangePolicy<>(0, n),
                       Permute<V>{out, field, order});
  field = out;
}

}  // namespace detail

template <int D>
void reorder_by_cell(Particles<D>& P, CellGrid<D>& grid) {
  const int n = P.n, nc = grid.ncells;
  if (n == 0) return;
  IntView keys("geosph::reorder::keys", n), order("geosph::reorder::order", n);
  // key = kind * ncells + cell: kinds stay in their ranges [wall | soil | fluid], cells inside them
  constexpr int kinds = 3;
  IntView offsets("geosph::reorder::offsets", kinds * nc + 1), counts("geosph::reorder::counts", kinds * nc);
  auto kind = P.kind;
  auto cell_of = grid.cell_of;
  Kokkos::parallel_for(
      "geosph::neighbour::reorder_keys", Kokkos::RangePolicy<>(0, n),
      KOKKOS_LAMBDA(int i) { keys(i) = kind(i) * nc + cell_of(i); });
  counting_sort(keys, n, kinds * nc, offsets, order, counts);
  P.for_each_field([&](const char*, auto& view, FieldIo) { detail::permute(view, order, n); });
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

template void reorder_by_cell<2>(Particles<2>&, CellGrid<2>&);
template void reorder_by_cell<3>(Particles<3>&, CellGrid<3>&);
template int remove_particles<2>(Particles<2>&, const IntView&);
template int remove_particles<3>(Particles<3>&, const IntView&);

}  // namespace geosph
