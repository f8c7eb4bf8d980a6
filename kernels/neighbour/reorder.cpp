#include "neighbour/reorder.hpp"

namespace geosph {
namespace detail {  // named, not anonymous: nvcc rejects device lambdas in internal-linkage functions

template <class V>
void permute(V& field, const IntView& order, int n) {
  V out(Kokkos::view_alloc(Kokkos::WithoutInitializing, field.label()), field.layout());
  const V in = field;
  constexpr int rank = int(V::rank);
  Kokkos::parallel_for(
      "geosph::neighbour::permute", Kokkos::RangePolicy<>(0, n), KOKKOS_LAMBDA(int k) {
        const int src = order(k);
        if constexpr (rank == 1) {
          out(k) = in(src);
        } else {
          for (int d = 0; d < int(in.extent(1)); ++d) out(k, d) = in(src, d);
        }
      });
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
  P.for_each_field([&](const char*, auto& view) { detail::permute(view, order, n); });
}

template void reorder_by_cell<2>(Particles<2>&, CellGrid<2>&);
template void reorder_by_cell<3>(Particles<3>&, CellGrid<3>&);

}  // namespace geosph
