// The water's pair law and its gather over neighbours (one functor for every fluid case; the
// launchers are in fluid_rates.cpp, the 2D SIMD lanes across particles in fluid_lanes.hpp).
#pragma once
#include "core/field_set.hpp"
#include "core/moment_matrix.hpp"
#include "materials/material_tables.hpp"
#include "neighbour/cell_grid.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/continuity.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/pressure_force.hpp"
#include "sph/sph_params.hpp"

namespace geosph {

// Porous = true in a coupled case: rho is the superficial density rho~ = n rho_w (seed 003 eq 3),
// which the continuity equation carries and the pressure term divides by (-grad p / rho~, eq 4);
// the density diffusion acts on the true density rho~ / n, so it does not smear the porosity
// step at a soil surface. Soil particles are not water: the fluid skips them (coupling/ passes
// the forces between the phases), and sieve walls, which stop soil only. The pressure gradient the
// water felt is kept (grad_p): the carriers interpolate it, so both phases see one gradient.
// OneFluid = true where the case has one fluid material and no sieve wall (most cases): the
// neighbour's material, and the two table reads it keys, are then not read (3 of the 16 values
// the 3D SIMD rows gather a lane). K: the smoothing kernel's type.
// Corrected (porous, 2D; [coupling] continuity = "corrected"): the continuity equation's
// divergence with the moment-matrix correction, d rho~_i / dt = -rho~_i tr(G M^-1), G = sum_j V_j
// (v_j - v_i) (x) grad W, M = sum_j V_j (x_j - x_i) (x) grad W, walls taking their extrapolated
// velocity vg (a linear field continued across the wall). Exact for a linear velocity field
// wherever M is invertible, also where water crosses a porosity step and each particle's volume
// m / rho~ changes by 1 / n: there the mass form sum_j m_j v_ij . grad W misses the divergence by
// a fraction, which the pressure, stiff as c0^2, turns into a head loss at the step
// (docs/validation/saturated_soil.md, the falling head). Its sums (14 in 2D) exceed a 3D gather's.
template <int D, bool Porous, bool OneFluid, KernelType K, bool Corrected = false>
struct FluidRates {
  static_assert(!Corrected || (Porous && D == 2), "the corrected continuity is porous, 2D");
  using Fields = ParticleFields<D, fluid_rates_access.fields()>;
  Fields P;
  CellGrid<D> grid;
  FluidTable fluids;
  WallTable walls;
  SphParams<D> prm;

  // The particle's own state, read once.
  struct Self {
    Vec<D> x, v;
    Real rho, p, inv_rho, n, rho_true;  // rho_true: rho / n (porous)
    int mat;
    FluidMaterial f;
    DiffusionCoefficients diff;
  };

  // The neighbour's fields from the particle Views.
  struct Views {
    KOKKOS_FORCEINLINE_FUNCTION bool is(const Fields& P, int j, Kind k) const {
      return P.kind(j) == int(k);
    }
    KOKKOS_FORCEINLINE_FUNCTION Real m(const Fields& P, int j) const { return P.m(j); }
    KOKKOS_FORCEINLINE_FUNCTION Real porosity(const Fields& P, int j) const {
      return P.porosity(j);
    }
    KOKKOS_FORCEINLINE_FUNCTION Real rho(const Fields& P, int j) const { return P.rho(j); }
    KOKKOS_FORCEINLINE_FUNCTION Real p(const Fields& P, int j) const { return P.p(j); }
    KOKKOS_FORCEINLINE_FUNCTION Vec<D> v(const Fields& P, int j) const { return load<D>(P.v, j); }
    KOKKOS_FORCEINLINE_FUNCTION Vec<D> vg(const Fields& P, int j) const { return load<D>(P.vg, j); }
  };

  // Summed terms: the density rate, the acceleration and (porous) its pressure part.
  // Corrected: then G (D x D), M (D x D) and the mass form's continuity term alone
  static constexpr int kG = 1 + 2 * D;
  static constexpr int N = Corrected ? kG + 2 * D * D + 1 : Porous ? 1 + 2 * D : 1 + D;

  // Everything neighbour j adds to particle i, written to c (nothing from soil or a sieve wall).
  // Masked (a SIMD row): zero unless keep, every load unconditional and every choice a select,
  // a skipped neighbour being a zero kernel gradient, which every term is proportional to.
  // Otherwise (keep is true) skipped neighbours return early: the scalar loop runs faster with
  // the branches (2D fluid gather 4.3 ms masked against 3.5 ms, bench/README.md).
  // GivenF: F_given is the kernel gradient factor, which the neighbour loop computed (the scalar
  // loop, the lanes); otherwise the law computes it from r.
  // Src: where the neighbour's fields are read (Views: the particle Views by index j; the SIMD
  // lanes across particles read a block's transposed records, fluid_lanes.hpp).
  template <bool Masked, class Src = Views, bool GivenF = !Masked>
  KOKKOS_FORCEINLINE_FUNCTION void pair(const Self& s, int j, const Vec<D>& r_ij, Real r, bool keep,
                                        Real (&c)[N], Real F_given = Real(0),
                                        const Src& src = Src{}) const {
    const int mat_j = OneFluid ? s.mat : P.mat(j);
    const bool wall = src.is(P, j, Kind::Wall), fluid = src.is(P, j, Kind::Fluid);
    Real F = GivenF ? F_given : prm.kernel.template dWdr_over_r_as<K>(r);
    if constexpr (Masked && OneFluid) {
      F = (keep & (fluid | wall)) ? F : Real(0);
    } else if constexpr (Masked) {
      // read for every neighbour (the wall table has at least one entry, Simulation sees to it)
      const int sieve = walls(wall ? mat_j : 0).sieve;
      F = (keep & (fluid | (wall & (sieve == 0)))) ? F : Real(0);
    } else if (!fluid && !(wall && !(!OneFluid && prm.sieve_walls && walls(mat_j).sieve))) {
      for (int k = 0; k < N; ++k) c[k] = 0;
      return;
    }
    const Vec<D> gradW = F * r_ij;
    const Real m_j = src.m(P, j), rho_j = src.rho(P, j), inv_rho_j = Real(1) / rho_j;
    // continuity uses the wall's own velocity, viscosity the Adami-extrapolated one
    const Vec<D> v_j = src.v(P, j);
    const Real cont = continuity_term(m_j, s.v - v_j, gradW);
    Real d = cont;
    const Real c_j = OneFluid ? s.f.c0 : fluids(fluid ? mat_j : s.mat).c0;
    Real n_j = 1;
    if constexpr (Porous) {
      const Real porosity_j = src.porosity(P, j);
      n_j = fluid ? porosity_j : Real(1);
    }
    // water away from soil has n = 1 exactly: the branch skips a division a pair there (same value)
    const Real t = Porous ? s.n * density_diffusion_term(s.diff, prm.gravity, s.rho_true,
                                                         n_j == Real(1) ? rho_j : rho_j / n_j,
                                                         m_j * inv_rho_j, r_ij, F)
                          : density_diffusion_term(s.diff, prm.gravity, s.rho, rho_j,
                                                   m_j * inv_rho_j, r_ij, F);
    const Real t_on = prm.diffusion == DensityDiffusion::None ? Real(0) : t;
    d += wall ? Real(0) : t_on;
    const Vec<D> ap = pressure_acceleration(m_j, s.p, src.p(P, j), s.inv_rho * inv_rho_j, gradW);
    Vec<D> vg_j;
    if constexpr (Masked) {
      const Vec<D> vw_j = src.vg(P, j);
      GEOSPH_UNROLL
      for (int a = 0; a < D; ++a) vg_j[a] = wall ? vw_j[a] : v_j[a];
    } else {
      for (int a = 0; a < D; ++a) vg_j[a] = wall ? P.vg(j, a) : v_j[a];
    }
    const Vec<D> av =
        viscous_acceleration<D, true>(prm, m_j, Real(0.5) * (s.f.c0 + c_j),
                                      Real(0.5) * (s.rho + rho_j), s.v - vg_j, r_ij, r, gradW);
    c[0] = Corrected ? (wall ? Real(0) : t_on) : d;  // Corrected: the diffusion alone
    GEOSPH_UNROLL
    for (int a = 0; a < D; ++a) {
      c[1 + a] = ap[a] + av[a];
      if constexpr (Porous) c[1 + D + a] = ap[a];
    }
    if constexpr (Corrected) {
      const Real V_j = m_j * inv_rho_j;
      const Vec<D> v_ji = vg_j - s.v;  // walls: their extrapolated velocity
      GEOSPH_UNROLL
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) {
          c[kG + a * D + b] = V_j * v_ji[a] * gradW[b];
          c[kG + D * D + a * D + b] = -V_j * r_ij[a] * gradW[b];
        }
      c[N - 1] = cont;
    }
  }

  // The density rate with the corrected divergence in place of the mass form's (the density
  // diffusion kept); a singular M (too few neighbours) keeps the mass form.
  KOKKOS_INLINE_FUNCTION static Real corrected_rate(Real rho_i, const Real* sum) {
    Real G[D][D], M[D][D], Minv[D][D];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        G[a][b] = sum[kG + a * D + b];
        M[a][b] = sum[kG + D * D + a * D + b];
      }
    if (!invert_moment_matrix<D>(M, Minv)) return sum[0] + sum[N - 1];
    Real div = 0;
    for (int a = 0; a < D; ++a)
      for (int c = 0; c < D; ++c) div += G[a][c] * Minv[c][a];
    return sum[0] - rho_i * div;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    Self s;
    s.x = load<D>(P.x, i);
    s.v = load<D>(P.v, i);
    s.rho = P.rho(i);
    s.p = P.p(i);
    s.inv_rho = Real(1) / s.rho;
    s.mat = P.mat(i);
    s.f = fluids(s.mat);
    s.diff = diffusion_coefficients(prm, s.f);
    s.n = Porous ? P.porosity(i) : Real(1);
    s.rho_true = s.rho / s.n;
    Real sum[N] = {};
    for (int a = 0; a < D; ++a) sum[1 + a] = prm.gravity[a];
    auto masked = [&](int j, const Vec<D>& r_ij, Real r, bool keep, Real(&c)[N])
                      GEOSPH_INLINE_LAMBDA { pair<true>(s, j, r_ij, r, keep, c); };
    auto branchy = [&](int j, const Vec<D>& r_ij, Real r, Real F, Real(&c)[N])
                       GEOSPH_INLINE_LAMBDA { pair<false>(s, j, r_ij, r, true, c, F); };
    const KernelGradientFactor<D, K> dWdr_over_r{prm.kernel};
    // the porous law does not vectorise (GCC 12 makes the porosity read a masked load it cannot
    // emulate): its rows take the scalar loop
    grid.template sum_over_neighbours<N, false, !Porous && CellGrid<D>::simd_rows>(
        s.x, i, masked, branchy, sum, dWdr_over_r);
    P.drho(i) = Corrected ? corrected_rate(s.rho, sum) : sum[0];
    Vec<D> acc;
    for (int a = 0; a < D; ++a) acc[a] = sum[1 + a];
    store<D>(P.a, i, acc);
    if constexpr (Porous) {
      Vec<D> pacc;
      for (int a = 0; a < D; ++a) pacc[a] = sum[1 + D + a];
      store<D>(P.grad_p, i, -s.rho * pacc);
    }
  }
};

}  // namespace geosph
