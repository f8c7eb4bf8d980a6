// The Verlet rows' build test, 8 candidates at a time with AVX-512 (host CPUs that have it, double
// precision): the candidates of one contiguous range of the cell-sorted positions are loaded,
// their minimum-image distances tested against the rows' radius, and the kept indices compressed
// in order into the row, so a row holds what the scalar loop would put there, in the same order
// (a candidate at the rows' radius to the last bit may fall either way; no sum reads it, a pair
// counts only inside the support).
// Elsewhere (GPUs, float, CPUs without AVX-512) GEOSPH_ROW_COLLECT_SIMD is 0 and the scalar loop
// in CellGrid::collect_row runs alone.
#pragma once

#include "core/real.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__) && !defined(__CUDA_ARCH__) &&                   \
    !defined(__HIP_DEVICE_COMPILE__) && !defined(__SYCL_DEVICE_ONLY__) && !defined(__CUDACC__) && \
    !defined(__HIPCC__)
#include <immintrin.h>

#include <type_traits>
#define GEOSPH_ROW_COLLECT_SIMD 1
#else
#define GEOSPH_ROW_COLLECT_SIMD 0
#endif

namespace geosph {

#if GEOSPH_ROW_COLLECT_SIMD
// One axis of 8 separations d on a periodic axis of length L, as the scalar minimum_image:
// d - L where d > L/2, else d + L where d < -L/2.
inline __m512d minimum_image_avx512(__m512d d, double L, double half) {
  const __m512d Lv = _mm512_set1_pd(L);
  const __mmask8 above = _mm512_cmp_pd_mask(d, _mm512_set1_pd(half), _CMP_GT_OQ);
  const __mmask8 below =
      _mm512_cmp_pd_mask(d, _mm512_set1_pd(-half), _CMP_LT_OQ) & __mmask8(~above);
  return _mm512_mask_add_pd(_mm512_mask_sub_pd(d, above, d, Lv), below, d, Lv);
}

// Component a of 8 consecutive points stored x, y(, z) per point at p (n of them valid): D
// contiguous (masked) loads and lane permutes, cheaper than strided gathers.
template <int D>
inline void load_components_avx512(const double* p, int n, __m512d (&out)[D]) {
  __m512d v[D];
  for (int k = 0; k < D; ++k) {
    const int valid = n * D - 8 * k;  // elements of this register inside the range
    const __mmask8 m = valid >= 8   ? __mmask8(0xFF)
                       : valid <= 0 ? __mmask8(0)
                                    : __mmask8((1u << valid) - 1u);
    v[k] = _mm512_maskz_loadu_pd(m, p + 8 * k);
  }
  for (int a = 0; a < D; ++a) {
    // lane l takes element e = D l + a of the concatenated registers
    alignas(64) long long first[8], second[8];
    for (int l = 0; l < 8; ++l) {
      const int e = D * l + a;
      first[l] = e < 16 ? e : 0;
      second[l] = e < 16 ? l : 8 + (e - 16);
    }
    __m512d t = _mm512_permutex2var_pd(v[0], _mm512_load_si512(first), v[1]);
    if constexpr (D == 3) t = _mm512_permutex2var_pd(t, _mm512_load_si512(second), v[2]);
    out[a] = t;
  }
}

// Appends the candidates s in [begin, end) of (sorted, xs) that lie within radius2 of xi (minimum
// image where period[a] > 0), are not self and not below lowest to out, starting at out[count];
// returns the new count. Like the scalar loop, out holds cap + 1 slots, entries past cap are
// counted but not written. A whole vector of 8 is stored only where it fits within the row's slots
// (register compress, then one store: a compressing store to memory is microcoded on Zen 4);
// otherwise the kept lanes are written one by one.
template <int D>
inline int collect_range_avx512(const double* xs, const int* sorted, int begin, int end,
                                const double (&xi)[D], int self, int lowest,
                                const double (&period)[D], const double (&half)[D], double radius2,
                                int* out, int count, int cap) {
  const __m256i self_v = _mm256_set1_epi32(self), lowest_v = _mm256_set1_epi32(lowest);
  const __m512d radius2_v = _mm512_set1_pd(radius2);
  for (int s = begin; s < end; s += 8) {
    const int n = end - s < 8 ? end - s : 8;
    const __mmask8 live = __mmask8((1u << n) - 1u);
    const __m256i j = _mm256_maskz_loadu_epi32(live, sorted + s);
    __m512d xc[D];
    load_components_avx512<D>(xs + std::size_t(s) * D, n, xc);
    __m512d r2 = _mm512_setzero_pd();
    for (int a = 0; a < D; ++a) {
      __m512d d = _mm512_sub_pd(_mm512_set1_pd(xi[a]), xc[a]);
      if (period[a] > 0.0) d = minimum_image_avx512(d, period[a], half[a]);
      r2 = a == 0 ? _mm512_mul_pd(d, d) : _mm512_fmadd_pd(d, d, r2);
    }
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, r2, radius2_v, _CMP_LT_OQ) &
                          _mm256_mask_cmpneq_epi32_mask(live, j, self_v) &
                          _mm256_mask_cmpge_epi32_mask(live, j, lowest_v);
    const int kept = __builtin_popcount(unsigned(keep));
    if (count + 8 <= cap + 1) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + count),
                          _mm256_maskz_compress_epi32(keep, j));
    } else {
      alignas(32) int lanes[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), j);
      int c = count;
      for (int l = 0; l < n; ++l)
        if (keep & (1u << l)) {
          out[c < cap ? c : cap] = lanes[l];
          ++c;
        }
    }
    count += kept;
  }
  return count;
}

// The cell scan's filter, 8 candidates at a time: candidates s in [begin, begin + n) (n <= 8) of
// (sorted, xs) inside radius2 of xi (minimum image where period[a] > 0; not at distance zero
// unless Coincident), not self, appended in order to j_out, r_out (component a in r_out[a]) and
// r2_out from slot count on (8 slots must be free there); returns the new count.
template <int D, bool Coincident, int W>
inline int filter_block_avx512(const double* xs, const int* sorted, int begin, int n,
                               const double (&xi)[D], int self, const double (&period)[D],
                               const double (&half)[D], double radius2, int* j_out,
                               double (*r_out)[W], double* r2_out, int count) {
  const __mmask8 live = __mmask8((1u << n) - 1u);
  const __m256i j = _mm256_maskz_loadu_epi32(live, sorted + begin);
  __m512d xc[D];
  load_components_avx512<D>(xs + std::size_t(begin) * D, n, xc);
  __m512d d[D];
  __m512d r2 = _mm512_setzero_pd();
  for (int a = 0; a < D; ++a) {
    d[a] = _mm512_sub_pd(_mm512_set1_pd(xi[a]), xc[a]);
    if (period[a] > 0.0) d[a] = minimum_image_avx512(d[a], period[a], half[a]);
    r2 = a == 0 ? _mm512_mul_pd(d[a], d[a]) : _mm512_fmadd_pd(d[a], d[a], r2);
  }
  __mmask8 keep = _mm512_mask_cmp_pd_mask(live, r2, _mm512_set1_pd(radius2), _CMP_LT_OQ) &
                  _mm256_mask_cmpneq_epi32_mask(live, j, _mm256_set1_epi32(self));
  if constexpr (!Coincident) keep &= _mm512_cmp_pd_mask(r2, _mm512_setzero_pd(), _CMP_GT_OQ);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(j_out + count),
                      _mm256_maskz_compress_epi32(keep, j));
  for (int a = 0; a < D; ++a)
    _mm512_storeu_pd(r_out[a] + count, _mm512_maskz_compress_pd(keep, d[a]));
  _mm512_storeu_pd(r2_out + count, _mm512_maskz_compress_pd(keep, r2));
  return count + __builtin_popcount(unsigned(keep));
}

// The kept entries of a Verlet row, 8 at a time: entries [begin, end) of nbr (end - begin a
// multiple of 8: rows are padded with self) whose minimum-image distance to xi is inside
// radius2 (and not zero unless Coincident), not self, compressed in row order to j_out, r_out
// (component a in r_out[a], W slots each) and r2_out from slot n on (each needs 8 slots past what
// it keeps); returns the new n. Positions x, y(, z) per point at x.
template <int D, bool Coincident, int W>
inline int compact_row_avx512(const double* x, const int* nbr, int begin, int end,
                              const double (&xi)[D], int self, const double (&period)[D],
                              const double (&half)[D], double radius2, int* j_out,
                              double (*r_out)[W], double* r2_out, int n) {
  const __m256i self_v = _mm256_set1_epi32(self);
  const __m512d radius2_v = _mm512_set1_pd(radius2);
  for (int s = begin; s < end; s += 8) {
    const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nbr + s));
    const __m256i base = _mm256_mullo_epi32(j, _mm256_set1_epi32(D));
    __m512d d[D];
    __m512d r2 = _mm512_setzero_pd();
    for (int a = 0; a < D; ++a) {
      const __m256i at = _mm256_add_epi32(base, _mm256_set1_epi32(a));  // x[j D + a]
      const __m512d xa = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), __mmask8(0xFF), at, x, 8);
      d[a] = _mm512_sub_pd(_mm512_set1_pd(xi[a]), xa);
      if (period[a] > 0.0) d[a] = minimum_image_avx512(d[a], period[a], half[a]);
      r2 = a == 0 ? _mm512_mul_pd(d[a], d[a]) : _mm512_fmadd_pd(d[a], d[a], r2);
    }
    __mmask8 keep =
        _mm512_cmp_pd_mask(r2, radius2_v, _CMP_LT_OQ) & _mm256_cmpneq_epi32_mask(j, self_v);
    if constexpr (!Coincident) keep &= _mm512_cmp_pd_mask(r2, _mm512_setzero_pd(), _CMP_GT_OQ);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(j_out + n),
                        _mm256_maskz_compress_epi32(keep, j));
    for (int a = 0; a < D; ++a)
      _mm512_storeu_pd(r_out[a] + n, _mm512_maskz_compress_pd(keep, d[a]));
    _mm512_storeu_pd(r2_out + n, _mm512_maskz_compress_pd(keep, r2));
    n += __builtin_popcount(unsigned(keep));
  }
  return n;
}

// Rows rec[l][0..8) of 8 records transposed: out[f * 8 + l] = rec[l][f] (8 loads, 24 permutes:
// cheaper than 8 gathers of 8 on Zen 4). The zero-masked forms with every lane kept: the plain
// ones start from an undefined register, which GCC 12 reports as maybe uninitialised.
inline void transpose_8x8_avx512(const double* const (&rec)[8], double* out) {
  constexpr __mmask8 all = 0xFF;
  __m512d r[8], t[8], u[8];
  for (int l = 0; l < 8; ++l) r[l] = _mm512_loadu_pd(rec[l]);
  for (int q = 0; q < 4;
       ++q) {  // t[2q]: fields 0 2 4 6 of rows 2q, 2q+1 interleaved; t[2q+1]: 1 3 5 7
    t[2 * q] = _mm512_maskz_unpacklo_pd(all, r[2 * q], r[2 * q + 1]);
    t[2 * q + 1] = _mm512_maskz_unpackhi_pd(all, r[2 * q], r[2 * q + 1]);
  }
  const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0),
                hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  for (int h = 0; h < 2;
       ++h) {  // rows 4h..4h+3: u[4h + f'] holds fields f', f' + 4 (f' = 0, 2, 1, 3)
    u[4 * h + 0] = _mm512_permutex2var_pd(t[4 * h], lo, t[4 * h + 2]);      // fields 0, 4
    u[4 * h + 1] = _mm512_permutex2var_pd(t[4 * h], hi, t[4 * h + 2]);      // fields 2, 6
    u[4 * h + 2] = _mm512_permutex2var_pd(t[4 * h + 1], lo, t[4 * h + 3]);  // fields 1, 5
    u[4 * h + 3] = _mm512_permutex2var_pd(t[4 * h + 1], hi, t[4 * h + 3]);  // fields 3, 7
  }
  const int field[4] = {0, 2, 1, 3};
  for (int q = 0; q < 4; ++q) {
    _mm512_store_pd(out + 8 * field[q], _mm512_maskz_shuffle_f64x2(all, u[q], u[4 + q], 0x44));
    _mm512_store_pd(out + 8 * (field[q] + 4),
                    _mm512_maskz_shuffle_f64x2(all, u[q], u[4 + q], 0xEE));
  }
}
#endif

}  // namespace geosph
