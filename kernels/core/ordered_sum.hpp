// Sums whose order does not depend on the thread count or the backend's reduction tree: fixed
// blocks of particles, each summed in index order in double by one thread, then the block sums
// in block order. A parallel_reduce's order follows the threads, and its last bits then differ
// between 1 and 2 threads; where such a sum feeds the state (the servo walls' loads) the whole
// run does, and where it feeds a probe the probe does.
#pragma once
#include <Kokkos_Core.hpp>

namespace geosph {

constexpr int ordered_sum_block = 256;  // particles a block: enough work for one thread

// Sum of term(i) over [begin, end), returned to the host (probes: off the hot path).
template <class Term>
double ordered_sum(const char* name, int begin, int end, const Term& term) {
  constexpr int block = ordered_sum_block;
  const int blocks = (end - begin + block - 1) / block;
  if (blocks <= 0) return 0;
  Kokkos::View<double*> part("geosph::ordered_sum::blocks", blocks);
  Kokkos::parallel_for(
      name, Kokkos::RangePolicy<>(0, blocks), KOKKOS_LAMBDA(int b) {
        const int lo = begin + b * block, hi = lo + block < end ? lo + block : end;
        double s = 0;
        for (int i = lo; i < hi; ++i) s += double(term(i));
        part(b) = s;
      });
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), part);
  double s = 0;
  for (int b = 0; b < blocks; ++b) s += h(b);
  return s;
}

// Array sums left on the device: out(k) = sum over i in [0, n) of what f(i, s) adds to s[k], for
// k < f.value_count. f is an ArraySum-style functor (operator()(int i, double* s) adding i's
// terms). `part` is the caller's scratch, grown here and kept, so a per-step sum allocates
// nothing after its first call. Each block writes only its own slice; the final pass reads them.
template <class Functor>
void ordered_array_sum(const char* name, int n, const Functor& f, const Kokkos::View<double*>& out,
                       Kokkos::View<double*>& part) {
  constexpr int block = ordered_sum_block;
  const int count = int(f.value_count);
  const int blocks = n > 0 ? (n + block - 1) / block : 0;
  if (int(part.extent(0)) < blocks * count)
    part = Kokkos::View<double*>("geosph::ordered_sum::blocks", std::size_t(blocks) * count);
  const auto slices = part;
  Kokkos::parallel_for(
      name, Kokkos::RangePolicy<>(0, blocks), KOKKOS_LAMBDA(int b) {
        double* s = &slices(std::size_t(b) * count);
        for (int k = 0; k < count; ++k) s[k] = 0;
        const int lo = b * block, hi = lo + block < n ? lo + block : n;
        for (int i = lo; i < hi; ++i) f(i, s);
      });
  Kokkos::parallel_for(
      "geosph::ordered_sum::blocks_in_order", Kokkos::RangePolicy<>(0, count),
      KOKKOS_LAMBDA(int k) {
        double s = 0;
        for (int b = 0; b < blocks; ++b) s += slices(std::size_t(b) * count + k);
        out(k) = s;
      });
}

}  // namespace geosph
