// The 2D water gather as SIMD lanes across particles (host CPUs with AVX-512, double precision):
// the L = 8 particles of a block walk their Verlet rows in lockstep, lane l summing particle
// i0 + l's row in row order. At each row position the 8 neighbours' records (x, y, v, vg, rho, p,
// 8 values, written by fill_fluid_records before the pass) are loaded and transposed, 8 loads
// and 24 permutes where the SIMD rows gather a field at a time, and their masses and kinds read
// one by one; the pair law is FluidRates::pair, reading the neighbour through a Lanes source.
// A sum over a row of ~22 entries did not pay as one SIMD loop (its lanes were the row's
// entries); across particles the lanes fill, and no horizontal sum is left (bench/README.md).
// Runs for one fluid without sieve walls (FluidRates<2, Porous, true, K>; Porous: soil and water
// in one case, the porosity read one by one with the mass and kind); the last, partial block
// runs the scalar gather.
#pragma once
#include <type_traits>

#include "neighbour/row_collect_simd.hpp"
#include "sph/fluid_gather.hpp"

// The lanes are built for host CPUs with AVX-512 in double precision; elsewhere the scalar
// gather runs alone.
#if GEOSPH_ROW_COLLECT_SIMD && !defined(GEOSPH_REAL_FLOAT)
#define GEOSPH_FLUID_LANES 1
#else
#define GEOSPH_FLUID_LANES 0
#endif

namespace geosph {

// Per-particle records of the values the lanes read from a neighbour: x, y, v (2), vg (2: the
// Adami velocity for walls, v otherwise), rho, p.
using PackView = Kokkos::View<Real* [8]>;

// Writes the records of particles [0, n) (every kind a row may hold).
inline void fill_fluid_records(const Particles<2>& P, const PackView& rec) {
  const Particles<2> Q = P;
  Kokkos::parallel_for(
      "geosph::sph::fluid_records", Kokkos::RangePolicy<>(0, P.n), KOKKOS_LAMBDA(int i) {
        const bool wall = Q.kind(i) == int(Kind::Wall);
        for (int a = 0; a < 2; ++a) {
          rec(i, a) = Q.x(i, a);
          rec(i, 2 + a) = Q.v(i, a);
          rec(i, 4 + a) = wall ? Q.vg(i, a) : Q.v(i, a);
        }
        rec(i, 6) = Q.rho(i);
        rec(i, 7) = Q.p(i);
      });
}

#if GEOSPH_FLUID_LANES
template <bool Porous, KernelType K>
struct FluidLanes {
  static constexpr int D = 2, L = 8;
  using Law = FluidRates<D, Porous, true, K>;
  using Self = typename Law::Self;
  static_assert(std::is_same<Real, double>::value, "8 lanes of double");
  static_assert(std::is_same<PackView::array_layout, Kokkos::LayoutRight>::value, "a record is 8 contiguous values");
  Law law;
  PackView records;

  // The neighbour's fields from a block's transposed records (field f of lane l at t[f L + l]),
  // its mass, kind and porosity from mk, kd and pn (the kinds as Real: the SIMD loop then holds
  // no integer vector, and its doubles fill whole 64-byte vectors).
  struct Lanes {
    const Real* t;
    const Real* mk;
    const Real* kd;
    const Real* pn;
    int l;
    KOKKOS_FORCEINLINE_FUNCTION Real porosity(const Particles<D>&, int) const { return pn[l]; }
    KOKKOS_FORCEINLINE_FUNCTION bool is(const Particles<D>&, int, Kind k) const { return kd[l] == Real(int(k)); }
    KOKKOS_FORCEINLINE_FUNCTION Real m(const Particles<D>&, int) const { return mk[l]; }
    KOKKOS_FORCEINLINE_FUNCTION Real rho(const Particles<D>&, int) const { return t[6 * L + l]; }
    KOKKOS_FORCEINLINE_FUNCTION Real p(const Particles<D>&, int) const { return t[7 * L + l]; }
    KOKKOS_FORCEINLINE_FUNCTION Vec<D> v(const Particles<D>&, int) const { return two(2); }
    KOKKOS_FORCEINLINE_FUNCTION Vec<D> vg(const Particles<D>&, int) const { return two(4); }
    KOKKOS_FORCEINLINE_FUNCTION Vec<D> two(int f) const {
      Vec<D> u;
      u[0] = t[f * L + l];
      u[1] = t[(f + 1) * L + l];
      return u;
    }
  };

  // Block b: fluid particles [i0, i0 + L).
  KOKKOS_INLINE_FUNCTION void operator()(int b) const {
    const Particles<D>& P = law.P;
    const int i0 = P.fluid_begin() + b * L, end = P.fluid_end();
    if (i0 + L > end) {
      for (int i = i0; i < end; ++i) law(i);
      return;
    }
    const CellGrid<D>& grid = law.grid;
    Self u;  // what every lane shares (one fluid)
    u.mat = P.mat(i0);
    u.f = law.fluids(u.mat);
    u.diff = diffusion_coefficients(law.prm, u.f);
    alignas(64) Real sx[L], sy[L], svx[L], svy[L], srho[L], sp[L], sinv[L], sn[L], strue[L];
    alignas(64) Real a0[L] = {}, a1[L] = {}, a2[L] = {}, g0[L] = {}, g1[L] = {};
    int cnt[L], longest = 0;
    for (int l = 0; l < L; ++l) {
      const int i = i0 + l;
      cnt[l] = grid.row_count(i);
      longest = cnt[l] > longest ? cnt[l] : longest;
      sx[l] = P.x(i, 0);
      sy[l] = P.x(i, 1);
      svx[l] = P.v(i, 0);
      svy[l] = P.v(i, 1);
      srho[l] = P.rho(i);
      sp[l] = P.p(i);
      sinv[l] = Real(1) / srho[l];
      sn[l] = Porous ? P.porosity(i) : Real(1);
      strue[l] = srho[l] / sn[l];
    }
    const Real radius2 = grid.support2;
    Real period[D], half[D];
    for (int a = 0; a < D; ++a) {
      period[a] = grid.periodic[a] ? grid.length[a] : Real(0);
      half[a] = Real(0.5) * grid.length[a];
    }
    const int* nbr = grid.row_nbr.data();
    const std::size_t stride = std::size_t(grid.row_stride);
    const Real* rec = records.data();
    const int* kind = P.kind.data();
    const Real* mass = P.m.data();
    const Real* porosity = Porous ? P.porosity.data() : nullptr;
    // Row positions in chunks of C: first every position's records (transposed), then its
    // separations, distances and kernel factors, then the law. The square root and the kernel
    // factor, at the head of each pair's chain of dependent operations, then run side by side
    // with those of the other positions instead of stalling the law (as the scalar loop's
    // buffered factors, CellGrid::Filter).
    constexpr int C = 32;
    const KernelGradientFactor<D, K> factor{law.prm.kernel};
    alignas(64) Real t[C][8 * L], mk[C][L], kd[C][L], pn[C][L];
    alignas(64) Real rx[C][L], ry[C][L], r2s[C][L], rs[C][L], fs[C][L];
    for (int k0 = 0; k0 < longest; k0 += C) {
      const int nk = longest - k0 < C ? longest - k0 : C;
      for (int q = 0; q < nk; ++q) {
        const int k = k0 + q;
        const Real* at[L];
        for (int l = 0; l < L; ++l) {
          // past its row's end a lane reads itself, at distance 0, which the law keeps out
          const int j = k < cnt[l] ? nbr[std::size_t(i0 + l) * stride + std::size_t(k)] : i0 + l;
          at[l] = rec + std::size_t(j) * 8;
          kd[q][l] = Real(kind[j]);
          mk[q][l] = mass[j];
          pn[q][l] = Porous ? porosity[j] : Real(1);
        }
        transpose_8x8_avx512(at, t[q]);
      }
      for (int q = 0; q < nk; ++q) {
#pragma omp simd simdlen(8)
        for (int l = 0; l < L; ++l) {
          Real d = sx[l] - t[q][l];  // minimum image, branch-free, as CellGrid::sum_row
          const Real dx = d - period[0] * (Real(d > half[0]) - Real(d < -half[0]));
          d = sy[l] - t[q][L + l];
          const Real dy = d - period[1] * (Real(d > half[1]) - Real(d < -half[1]));
          const Real r2 = dx * dx + dy * dy, r = math::sqrt(r2);
          rx[q][l] = dx;
          ry[q][l] = dy;
          r2s[q][l] = r2;
          rs[q][l] = r;
          fs[q][l] = factor(r);
        }
      }
      for (int q = 0; q < nk; ++q) {
#pragma omp simd simdlen(8)
        for (int l = 0; l < L; ++l) {
          Self s;  // field by field: a copy of u as a whole keeps the loop from vectorising
          s.mat = u.mat;
          s.f.c0 = u.f.c0;  // the only material fields the law reads
          s.diff.scale = u.diff.scale;
          s.diff.hydrostatic = u.diff.hydrostatic;
          s.n = sn[l];
          s.x[0] = sx[l];
          s.x[1] = sy[l];
          s.v[0] = svx[l];
          s.v[1] = svy[l];
          s.rho = srho[l];
          s.p = sp[l];
          s.inv_rho = sinv[l];
          s.rho_true = strue[l];
          Vec<D> rij;
          rij[0] = rx[q][l];
          rij[1] = ry[q][l];
          const Real r2 = r2s[q][l];
          Real c[Law::N];
          // j = -1: with one fluid the law reads the neighbour only through the source
          law.template pair<true, Lanes, true>(s, -1, rij, rs[q][l], (r2 < radius2) & (r2 > Real(0)), c, fs[q][l],
                                               Lanes{t[q], mk[q], kd[q], pn[q], l});
          a0[l] += c[0];
          a1[l] += c[1];
          a2[l] += c[2];
          if constexpr (Porous) {
            g0[l] += c[3];
            g1[l] += c[4];
          }
        }
      }
    }
    for (int l = 0; l < L; ++l) {
      const int i = i0 + l;
      P.drho(i) = a0[l];
      P.a(i, 0) = law.prm.gravity[0] + a1[l];
      P.a(i, 1) = law.prm.gravity[1] + a2[l];
      if constexpr (Porous) {
        P.grad_p(i, 0) = -srho[l] * g0[l];
        P.grad_p(i, 1) = -srho[l] * g1[l];
      }
    }
  }
};
#endif

}  // namespace geosph
