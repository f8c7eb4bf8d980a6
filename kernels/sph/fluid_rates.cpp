#include "sph/fluid_rates.hpp"

#include "sph/artificial_viscosity.hpp"
#include "sph/continuity.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/pressure_force.hpp"

namespace geosph {

// Porous = true in a coupled case: rho is the superficial density rho~ = n rho_w (seed 003 eq 3),
// which the continuity equation carries and the pressure term divides by (-grad p / rho~, eq 4);
// the density diffusion acts on the true density rho~ / n, so it does not smear the porosity
// step at a soil surface. Soil particles are not water: the fluid skips them (coupling/ passes
// the forces between the phases), and sieve walls, which stop soil only. The pressure gradient the
// water felt is kept (grad_p): the carriers interpolate it, so both phases see one gradient.
template <int D, bool Porous>
struct FluidRates {
  Particles<D> P;
  CellGrid<D> grid;
  FluidTable fluids;
  WallTable walls;
  SphParams<D> prm;

  // The particle's own state, read once.
  struct Self {
    Vec<D> x, v;
    Real rho, p, inv_rho, n;
    int mat;
    FluidMaterial f;
    DiffusionCoefficients diff;
  };

  // Everything neighbour j adds to particle i (nothing from soil or a sieve wall).
  KOKKOS_FORCEINLINE_FUNCTION void pair(const Self& s, int j, const Vec<D>& r_ij, Real r,
                                        Real& drho, Vec<D>& acc, Vec<D>& pacc) const {
    const int kind_j = P.kind(j), mat_j = P.mat(j);
    const bool wall = kind_j == int(Kind::Wall);
    if (kind_j == int(Kind::Soil) || (prm.sieve_walls && wall && walls(mat_j).sieve)) return;
    const Real F = prm.kernel.dWdr_over_r(r);
    const Vec<D> gradW = F * r_ij;
    const Real m_j = P.m(j), rho_j = P.rho(j), inv_rho_j = Real(1) / rho_j;
    // continuity uses the wall's own velocity, viscosity the Adami-extrapolated one
    const Vec<D> v_j = load<D>(P.v, j);
    Real d = continuity_term(m_j, s.v - v_j, gradW);
    const Real c_j = wall ? s.f.c0 : fluids(wall ? s.mat : mat_j).c0;
    if (prm.diffusion != DensityDiffusion::None) {
      const Real n_j = Porous ? (wall ? Real(1) : P.porosity(j)) : Real(1);
      const Real t = Porous ? s.n * density_diffusion_term(s.diff, prm.gravity, s.rho / s.n, rho_j / n_j,
                                                            m_j * inv_rho_j, r_ij, F)
                            : density_diffusion_term(s.diff, prm.gravity, s.rho, rho_j, m_j * inv_rho_j, r_ij, F);
      d += wall ? Real(0) : t;
    }
    const Vec<D> ap = pressure_acceleration(m_j, s.p, P.p(j), s.inv_rho * inv_rho_j, gradW);
    Vec<D> vg_j;
    for (int a = 0; a < D; ++a) vg_j[a] = wall ? P.vg(j, a) : v_j[a];
    const Vec<D> av = viscous_acceleration<D, true>(prm, m_j, Real(0.5) * (s.f.c0 + c_j), Real(0.5) * (s.rho + rho_j),
                                           s.v - vg_j, r_ij, r, gradW);
    drho += d;
    for (int a = 0; a < D; ++a) {
      acc[a] += ap[a] + av[a];
      if (Porous) pacc[a] += ap[a];
    }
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
    Real drho = 0;
    Vec<D> acc = prm.gravity, pacc = Vec<D>::zero();
    grid.for_each_neighbour(s.x, i, [&](int j, const Vec<D>& r_ij, Real r) GEOSPH_INLINE_LAMBDA {
      pair(s, j, r_ij, r, drho, acc, pacc);
    });
    P.drho(i) = drho;
    store<D>(P.a, i, acc);
    if (Porous) store<D>(P.grad_p, i, -s.rho * pacc);
  }
};

template <int D>
void compute_fluid_rates(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids,
                         const WallTable& walls, const SphParams<D>& prm) {
  if (P.fluid_end() <= P.fluid_begin()) return;
  // Dynamic schedule: work per particle varies (free surface, walls); results do not depend on it
  // because each particle writes only itself.
  const Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>> range(P.fluid_begin(), P.fluid_end());
  if (P.coupling_fields)
    Kokkos::parallel_for("geosph::sph::fluid_rates_porous", range, FluidRates<D, true>{P, grid, fluids, walls, prm});
  else
    Kokkos::parallel_for("geosph::sph::fluid_rates", range, FluidRates<D, false>{P, grid, fluids, walls, prm});
}

template void compute_fluid_rates<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&,
                                     const WallTable&, const SphParams<2>&);
template void compute_fluid_rates<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&,
                                     const WallTable&, const SphParams<3>&);

}  // namespace geosph
