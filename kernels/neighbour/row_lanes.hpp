// Verlet rows walked as SIMD lanes across particles (host CPUs with AVX-512, double precision):
// the L = 8 particles of a block walk their rows in lockstep, lane l taking particle i0 + l's row
// in row order. At each row position the 8 neighbours' records (W values a particle, written by
// the gather's own fill pass) are loaded and transposed, 8 loads and 24 permutes a block of 8
// values where a SIMD row gathers a field at a time. The row positions run in chunks of C: first
// every position's records (and the scalar fields the caller fetches one by one), then in a loop
// of their own the positions' separations, square roots and kernel factors (the head of each
// pair's dependency chain, which otherwise stalled the law's loop), then the caller's law, one
// SIMD loop over the lanes a position. Past its row's end a lane reads itself, at distance zero,
// kept by no law. The water (sph/fluid_lanes.hpp) and the soil (soil/soil_lanes.hpp) gathers run
// on it.
#pragma once
#include <cstddef>

#include "neighbour/cell_grid.hpp"
#include "neighbour/row_collect_simd.hpp"

#if GEOSPH_ROW_COLLECT_SIMD && !defined(GEOSPH_REAL_FLOAT)
#define GEOSPH_ROW_LANES_ACROSS 1
#else
#define GEOSPH_ROW_LANES_ACROSS 0
#endif

namespace geosph {

#if GEOSPH_ROW_LANES_ACROSS
// One chunk's buffers: field f of block h of lane l's neighbour at position q in t[q][h][f L + l];
// its separation (minimum image), r^2, r and kernel factor.
template <int D, int W, int C>
struct RowLaneChunk {
  static constexpr int L = 8, B = W / 8;
  static_assert(W % 8 == 0, "records of whole blocks of 8");
  alignas(64) double t[C][B][8 * L];
  alignas(64) double rd[C][D][L], r2[C][L], r[C][L], F[C][L];
  // Whether lane l's entry at q is a neighbour: inside the support, not itself (nor coincident).
  KOKKOS_FORCEINLINE_FUNCTION bool keep(int q, int l, double support2) const {
    return (r2[q][l] < support2) & (r2[q][l] > 0.0);
  }
};

// Walks the rows of particles [i0, i0 + 8) (at positions sx) over the records rec. At each
// position q of a chunk, fetch(q, js) reads whatever the caller takes one by one (js: the lanes'
// neighbours); then law(chunk, q) runs for every position of the chunk, in row order.
template <int D, int W, int C, class Factor, class Fetch, class Law>
KOKKOS_FORCEINLINE_FUNCTION void walk_rows_as_lanes(const CellGrid<D>& grid, int i0,
                                                    const double* rec, const double (&sx)[D][8],
                                                    const Factor& factor, Fetch&& fetch,
                                                    Law&& law) {
  using Chunk = RowLaneChunk<D, W, C>;
  constexpr int L = Chunk::L, B = Chunk::B;
  int cnt[L], longest = 0;
  for (int l = 0; l < L; ++l) {
    cnt[l] = grid.row_count(i0 + l);
    longest = cnt[l] > longest ? cnt[l] : longest;
  }
  double period[D], half[D];
  for (int a = 0; a < D; ++a) {
    period[a] = grid.periodic[a] ? grid.length[a] : 0.0;
    half[a] = 0.5 * grid.length[a];
  }
  const int* nbr = grid.row_nbr.data();
  const std::size_t stride = std::size_t(grid.row_stride);
  Chunk b;
  for (int k0 = 0; k0 < longest; k0 += C) {
    const int nk = longest - k0 < C ? longest - k0 : C;
    for (int q = 0; q < nk; ++q) {
      const int k = k0 + q;
      int js[L];
      for (int l = 0; l < L; ++l)
        js[l] = k < cnt[l] ? nbr[std::size_t(i0 + l) * stride + std::size_t(k)] : i0 + l;
      for (int h = 0; h < B; ++h) {
        const double* at[L];
        for (int l = 0; l < L; ++l) at[l] = rec + std::size_t(js[l]) * W + 8 * h;
        transpose_8x8_avx512(at, b.t[q][h]);
      }
      fetch(q, js);
    }
    for (int q = 0; q < nk; ++q) {
#pragma omp simd simdlen(8)
      for (int l = 0; l < L; ++l) {
        double r2 = 0;
        GEOSPH_UNROLL
        for (int a = 0; a < D; ++a) {  // minimum image, branch-free, as CellGrid::sum_row
          const double d = sx[a][l] - b.t[q][0][a * L + l];
          const double da = d - period[a] * (double(d > half[a]) - double(d < -half[a]));
          b.rd[q][a][l] = da;
          r2 = a == 0 ? da * da : r2 + da * da;
        }
        const double r = math::sqrt(r2);
        b.r2[q][l] = r2;
        b.r[q][l] = r;
        b.F[q][l] = factor(r);
      }
    }
    for (int q = 0; q < nk; ++q) law(b, q);
  }
}
#endif

}  // namespace geosph
