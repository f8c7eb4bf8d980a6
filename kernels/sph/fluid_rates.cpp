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

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Vec<D> x_i = load<D>(P.x, i);
    const Vec<D> v_i = load<D>(P.v, i);
    const Real rho_i = P.rho(i), p_i = P.p(i), inv_rho_i = Real(1) / rho_i;
    const int mat_i = P.mat(i);
    const FluidMaterial f_i = fluids(mat_i);
    const DiffusionCoefficients diff = diffusion_coefficients(prm, f_i);
    const bool diffuse = prm.diffusion != DensityDiffusion::None;
    Real drho = 0;
    Vec<D> acc = prm.gravity;
    const Real n_i = Porous ? P.porosity(i) : Real(1);
    Vec<D> pacc = Vec<D>::zero();
    grid.for_each_neighbour(x_i, i, [&](int j, const Vec<D>& r_ij, Real r) GEOSPH_INLINE_LAMBDA {
      const int kind_j = P.kind(j);
      if (kind_j == int(Kind::Soil)) return;
      const Real F = prm.kernel.dWdr_over_r(r);
      const Vec<D> gradW = F * r_ij;
      const Real m_j = P.m(j), rho_j = P.rho(j), inv_rho_j = Real(1) / rho_j;
      const bool wall = kind_j == int(Kind::Wall);
      if (wall && walls(P.mat(j)).sieve) return;
      // continuity uses the wall's own velocity, viscosity the Adami-extrapolated one
      const Vec<D> v_j = load<D>(P.v, j);
      drho += continuity_term(m_j, v_i - v_j, gradW);
      Real c_j = f_i.c0;
      if (!wall) {
        const int mat_j = P.mat(j);
        if (mat_j != mat_i) c_j = fluids(mat_j).c0;
        if (diffuse) {
          if (Porous)
            drho += n_i * density_diffusion_term(diff, prm.gravity, rho_i / n_i, rho_j / P.porosity(j),
                                                 m_j * inv_rho_j, r_ij, F);
          else
            drho += density_diffusion_term(diff, prm.gravity, rho_i, rho_j, m_j * inv_rho_j, r_ij, F);
        }
      }
      const Vec<D> ap = pressure_acceleration(m_j, p_i, P.p(j), inv_rho_i * inv_rho_j, gradW);
      acc += ap;
      if (Porous) pacc += ap;
      const Vec<D> v_ij = v_i - (wall ? load<D>(P.vg, j) : v_j);
      acc += viscous_acceleration(prm, m_j, Real(0.5) * (f_i.c0 + c_j), Real(0.5) * (rho_i + rho_j),
                                  v_ij, r_ij, r, gradW);
    });
    P.drho(i) = drho;
    store<D>(P.a, i, acc);
    if (Porous) store<D>(P.grad_p, i, -rho_i * pacc);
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
