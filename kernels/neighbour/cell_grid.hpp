// Uniform cell-linked list over a fixed domain box, periodic along chosen axes.
// Cells are at least support/reach wide, so all neighbours of a particle lie in the
// (2 reach + 1)^D cells around it. reach 2 makes ~30 % fewer distance checks, but reach 1 runs
// the 2D force loop 1.3x faster on CPUs (3 long contiguous row ranges beat 5 short ones;
// bench/README.md), so reach is 1. `sorted` lists particle indices cell by cell, ascending inside a cell (a
// stable order, so every sum over neighbours runs in the same order on any thread count).
//
// The neighbour loop is written once here: callers pass a "pair law" callable
// f(j, r_ij, r) with r_ij = x_i - x_j (minimum image on periodic axes), 0 < r < support.
#pragma once
#include "core/compat.hpp"
#include "core/particles.hpp"
#include "core/vec.hpp"

namespace geosph {

template <int D>
struct CellGrid {
  static constexpr int reach = 1;  // cells per support radius (cell edge >= support / reach)
  Real lo[D];        // domain lower corner
  Real length[D];    // domain edge lengths
  Real inv_cell[D];  // 1 / cell edge length
  int nc[D];         // cells per axis
  int periodic[D];   // 1 if the axis is periodic
  Real support2;     // squared interaction radius
  int ncells = 0;
  IntView cell_start;  // ncells + 1 offsets into `sorted`
  IntView sorted;      // particle indices ordered by cell
  IntView cell_of;     // linear cell index of each particle
  IntView counts;      // scratch for the counting sort (ncells)

  KOKKOS_INLINE_FUNCTION int axis_cell(Real xa, int a) const {
    int c = int(math::floor((xa - lo[a]) * inv_cell[a]));
    if (c < 0) c = periodic[a] ? c + nc[a] : 0;
    if (c >= nc[a]) c = periodic[a] ? c - nc[a] : nc[a] - 1;
    return c;
  }

  KOKKOS_INLINE_FUNCTION int linear_cell(const Vec<D>& x) const {
    int idx = 0;
    for (int a = D - 1; a >= 0; --a) idx = idx * nc[a] + axis_cell(x[a], a);
    return idx;
  }

  // Shortest separation vector on periodic axes.
  KOKKOS_INLINE_FUNCTION void minimum_image(Vec<D>& d) const {
    for (int a = 0; a < D; ++a) {
      if (!periodic[a]) continue;
      if (d[a] > Real(0.5) * length[a]) d[a] -= length[a];
      else if (d[a] < Real(-0.5) * length[a]) d[a] += length[a];
    }
  }

  // Calls f(j, r_ij, r) for every particle j != self within the support of point xi.
  // Cells are support/reach wide; the (2 reach + 1) cells of a row along axis 0 are contiguous in
  // `sorted`, so each row is one range (two where a periodic axis 0 wraps).
  template <class XView, class F>
  KOKKOS_INLINE_FUNCTION void for_each_neighbour(const XView& x, const Vec<D>& xi, int self,
                                                 F&& f) const {
    int ci[D];
    for (int a = 0; a < D; ++a) ci[a] = axis_cell(xi[a], a);
    constexpr int span = 2 * reach + 1;
    constexpr int rows = (D == 2) ? span : span * span;
    for (int o = 0; o < rows; ++o) {
      int code = o, base = 0, stride = nc[0];
      bool inside = true;
      for (int a = 1; a < D; ++a) {
        int c = ci[a] + (code % span) - reach;
        code /= span;
        if (c < 0 || c >= nc[a]) {
          if (!periodic[a]) { inside = false; break; }
          c = (c < 0) ? c + nc[a] : c - nc[a];
        }
        base += c * stride;
        stride *= nc[a];
      }
      if (!inside) continue;
      int lo = ci[0] - reach, hi = ci[0] + reach;
      int lo2 = 0, hi2 = -1;  // second range where axis 0 wraps
      if (periodic[0]) {
        if (lo < 0) { lo2 = lo + nc[0]; hi2 = nc[0] - 1; lo = 0; }
        else if (hi >= nc[0]) { lo2 = 0; hi2 = hi - nc[0]; hi = nc[0] - 1; }
      } else {
        lo = lo < 0 ? 0 : lo;
        hi = hi >= nc[0] ? nc[0] - 1 : hi;
      }
      visit_range(x, xi, self, cell_start(base + lo), cell_start(base + hi + 1), f);
      if (hi2 >= lo2) visit_range(x, xi, self, cell_start(base + lo2), cell_start(base + hi2 + 1), f);
    }
  }

 private:
  template <class XView, class F>
  KOKKOS_INLINE_FUNCTION void visit_range(const XView& x, const Vec<D>& xi, int self, int begin,
                                          int end, F& f) const {
    for (int s = begin; s < end; ++s) {
      const int j = sorted(s);
      if (j == self) continue;
      Vec<D> rij;
      for (int a = 0; a < D; ++a) rij[a] = xi[a] - x(j, a);
      minimum_image(rij);
      const Real r2 = dot(rij, rij);
      if (r2 >= support2 || r2 <= Real(0)) continue;
      f(j, rij, math::sqrt(r2));
    }
  }
};

// Rebuilds cell_of, cell_start and sorted for particles [0, n) (device, every step).
template <int D>
void build_cell_list(CellGrid<D>& grid, const VectorView<D>& x, int n);

// Stable counting sort: order[k] lists indices [0, n) by ascending key, ascending index within a
// key. offsets (nbins + 1) receives the bin starts. Deterministic for any thread count.
// counts is scratch of at least nbins entries.
void counting_sort(const IntView& keys, int n, int nbins, const IntView& offsets,
                   const IntView& order, const IntView& counts);

}  // namespace geosph
