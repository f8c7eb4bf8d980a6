#include "coupling/interaction.hpp"

#include "core/moment_matrix.hpp"

namespace geosph {

template <int D>
struct CarrierInteraction {
  using Fields = ParticleFields<D, interaction_access.fields()>;
  Fields P;
  CellGrid<D> grid;
  SoilTable soils;
  WallTable walls;
  CouplingParams<D> cp;

  KOKKOS_INLINE_FUNCTION void operator()(int a) const {
    const Vec<D> x_a = load<D>(P.x, a);
    const SoilMaterial s = soils(P.mat(a));
    if (!(s.grain_density > Real(0))) {  // a film: no grains, no coupling (the water skips it)
      store<D>(P.coupling_force, a, Vec<D>::zero());
      P.water_weight(a) = 0;
      return;
    }
    Real S = 0, SW = 0, SP = 0;
    Vec<D> U = Vec<D>::zero(), U0 = Vec<D>::zero(), A = Vec<D>::zero();
    Vec<D> Gp = Vec<D>::zero(), Gv = Vec<D>::zero(), Gw = Vec<D>::zero();
    Real M[D][D] = {};
    grid.template for_each_neighbour<true>(
        x_a, a, [&](int j, const Vec<D>& r_aj, Real r) GEOSPH_INLINE_LAMBDA {
          const int kind_j = P.kind(j);
          if (kind_j == int(Kind::Soil)) return;
          Real V;
          const Real W = cp.kernel.W(r);
          if (kind_j == int(Kind::Fluid)) {
            V = P.m(j) / P.rho(j);
            const Real VW = V * W;
            S += VW;
            U += VW * load<D>(P.v, j);
            U0 += VW * load<D>(P.v0, j);
            A += VW * load<D>(P.a, j);
            Gw += VW * load<D>(P.grad_p, j);
            if (!cp.corrected_gradient) return;
          } else {
            if (!cp.corrected_gradient) return;
            const WallMaterial wm = walls(P.mat(j));
            if (wm.fluid < 0) return;
            V = P.m(j) / wm.rho_ref;
          }
          const Real p_j = P.p(j);
          const Vec<D> gradW = cp.kernel.dWdr_over_r(r) * r_aj;
          SW += V * W;
          SP += V * W * p_j;
          Gp += (V * p_j) * gradW;
          Gv += V * gradW;
          for (int k = 0; k < D; ++k)
            for (int l = 0; l < D; ++l) M[k][l] -= V * r_aj[k] * gradW[l];
        });
    const bool fixed = s.fixed != 0;
    if (!(S > Real(0))) {
      store<D>(P.coupling_force, a, Vec<D>::zero());
      P.water_weight(a) = 0;
      if (fixed) store<D>(P.a, a, Vec<D>::zero());
      return;
    }
    Vec<D> gradp;
    if (cp.model == InteractionModel::Seed003Eq8) {
      gradp = cp.rho_w * cp.gravity;
    } else if (!cp.corrected_gradient) {
      gradp = (Real(1) / S) * Gw;
    } else {
      const Vec<D> G = Gp - (SP / SW) * Gv;
      Real Minv[D][D];
      if (invert_moment_matrix<D>(M, Minv)) {
        for (int l = 0; l < D; ++l) {
          Real t = 0;
          for (int k = 0; k < D; ++k) t += G[k] * Minv[k][l];
          gradp[l] = t;
        }
      } else {
        gradp = G;
      }
    }
    const Real m_a = P.m(a), V = m_a / P.rho(a), Vs = m_a / s.grain_density;
    const Real n = P.porosity(a), wet = P.wet(a), inv_S = Real(1) / S;
    const Vec<D> v_a = load<D>(P.v, a);
    const Vec<D> du_now = inv_S * U - v_a;
    const Vec<D> buoyancy = (-wet * Vs) * gradp;
    const DragInputs q{
        n, math::sqrt(dot(du_now, du_now)), cp.mu, cp.rho_w, s.grain_diameter, s.permeability};
    Real K = wet * drag_coefficient(cp.drag, q) * V;  // N per m/s of slip
    if (cp.model == InteractionModel::Seed003Eq8) K /= n;
    Vec<D> du = du_now;
    const Real Mw = wet * n * cp.rho_w * V;
    if (cp.dt > Real(0) && K > Real(0) && Mw > Real(0) && cp.stepping != DragStepping::Explicit) {
      const Real inv_m = (fixed ? Real(0) : Real(1) / m_a) + Real(1) / Mw;
      const Real dt_over_tau = cp.dt * K * inv_m;
      if (cp.stepping == DragStepping::Implicit || dt_over_tau > Real(0.5)) {
        const Vec<D> a_c = fixed ? Vec<D>::zero() : load<D>(P.a, a) + (Real(1) / m_a) * buoyancy;
        const Vec<D> a_w = inv_S * A - (Real(1) / Mw) * buoyancy;
        const Vec<D> du_n = inv_S * U0 - load<D>(P.v0, a);
        du = (Real(1) / (Real(1) + dt_over_tau)) * (du_n + cp.dt * (a_w - a_c));
      }
    }
    const Vec<D> F = K * du + buoyancy;
    store<D>(P.coupling_force, a, F);
    P.water_weight(a) = S;
    store<D>(P.a, a, fixed ? Vec<D>::zero() : load<D>(P.a, a) + (Real(1) / m_a) * F);
  }
};

template <int D>
struct WaterInteraction {
  using Fields = ParticleFields<D, interaction_access.fields()>;
  Fields P;
  CellGrid<D> grid;
  CouplingParams<D> cp;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Vec<D> x_i = load<D>(P.x, i);
    Vec<D> f = Vec<D>::zero();  // sum_a F_a W_ia / S_a (times V_i: the force)
    if (!beyond_soil(cp, grid.periodic, x_i, cp.kernel.support()))
      grid.template for_each_neighbour<true, true>(
          x_i, i, [&](int j, const Vec<D>&, Real r) GEOSPH_INLINE_LAMBDA {
            if (P.kind(j) != int(Kind::Soil)) return;
            const Real S = P.water_weight(j);
            if (!(S > Real(0))) return;
            f -= (cp.kernel.W(r) / S) * load<D>(P.coupling_force, j);
          });
    const Real V_i = P.m(i) / P.rho(i);
    store<D>(P.coupling_force, i, V_i * f);
    store<D>(P.a, i, load<D>(P.a, i) + (V_i / P.m(i)) * f);
  }
};

template <int D>
void compute_interaction(const Particles<D>& P, const CellGrid<D>& grid,
                         const CellGrid<D>& solid_grid, const SoilTable& soils,
                         const WallTable& walls, const CouplingParams<D>& cp) {
  if (P.soil_end() > P.soil_begin())
    Kokkos::parallel_for(
        "geosph::coupling::carriers",
        Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>>(P.soil_begin(), P.soil_end()),
        CarrierInteraction<D>{typename CarrierInteraction<D>::Fields(P), grid, soils, walls, cp});
  if (P.fluid_end() > P.fluid_begin())
    Kokkos::parallel_for(
        "geosph::coupling::water",
        Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>>(P.fluid_begin(), P.fluid_end()),
        WaterInteraction<D>{typename WaterInteraction<D>::Fields(P), solid_grid, cp});
}

template <int D>
void add_held_coupling_force(const Particles<D>& P, const SoilTable& soils) {
  if (P.soil_end() <= P.soil_begin()) return;
  const ParticleFields<D, held_coupling_access.fields()> Q(P);
  Kokkos::parallel_for(
      "geosph::coupling::held_force", Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
      KOKKOS_LAMBDA(int a) {
        if (soils(Q.mat(a)).fixed) {
          store<D>(Q.a, a, Vec<D>::zero());
          return;
        }
        store<D>(Q.a, a, load<D>(Q.a, a) + (Real(1) / Q.m(a)) * load<D>(Q.coupling_force, a));
      });
}

template void add_held_coupling_force<2>(const Particles<2>&, const SoilTable&);
template void add_held_coupling_force<3>(const Particles<3>&, const SoilTable&);
template void compute_interaction<2>(const Particles<2>&, const CellGrid<2>&, const CellGrid<2>&,
                                     const SoilTable&, const WallTable&, const CouplingParams<2>&);
template void compute_interaction<3>(const Particles<3>&, const CellGrid<3>&, const CellGrid<3>&,
                                     const SoilTable&, const WallTable&, const CouplingParams<3>&);

}  // namespace geosph
