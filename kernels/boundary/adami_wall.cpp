#include "boundary/adami_wall.hpp"

#include "soil/stress.hpp"
#include "sph/tait_eos.hpp"

namespace geosph {

template <int D>
struct AdamiWall {
  using Fields = ParticleFields<D, wall_state_access.fields()>;
  Fields P;
  CellGrid<D> grid;
  FluidTable fluids;
  WallTable walls;
  SoilTable soils;
  SphParams<D> prm;
  bool soil_only;

  KOKKOS_INLINE_FUNCTION void operator()(int w) const {
    const bool porous = P.coupling_fields;
    const Vec<D> x_w = load<D>(P.x, w);
    const Vec<D> v_w = load<D>(P.v, w);
    const WallMaterial wm = walls(P.mat(w));
    // the normals (the wall's own from its wall neighbours, the fluid's or soil's direction) serve
    // only the slip laws' mirror: a no-slip wall skips its wall neighbours (its Verlet row, if it
    // has one, holds none: Simulation::row_floor)
    const bool wall_normal = wm.slip != WallSlip::NoSlip;
    Real sumW = 0, sumPW = 0, sumWs = 0, sumWall = 0;
    Vec<D> sumRhoRW = Vec<D>::zero(), sumRhoRWs = Vec<D>::zero(), sumVW = Vec<D>::zero();
    Real sumWallS = 0;
    Vec<D> sumVWS = Vec<D>::zero();
    Vec<D> sumGrad = Vec<D>::zero();      // points from the wall into the fluid / soil
    Vec<D> sumGradWall = Vec<D>::zero();  // along the wall's own normal (the wall's geometry)
    SymTensor sumSigW = SymTensor::zero();
    // A wall whose Verlet row holds only walls has no fluid or soil in reach until the rows are
    // rebuilt: its sums stay zero, so its loop (the costly part) is skipped.
    bool reach = !(w < grid.rows);
    for (std::size_t k = reach ? 0 : grid.row_begin(w), end = reach ? 0 : grid.row_end(w);
         k < end && !reach; ++k)
      reach = P.kind(grid.row_nbr(k)) != int(Kind::Wall);
    // Soil sub-steps scan a grid of walls and soil without rows. A wall whose cells hold no soil
    // (storage order: soil indices follow the walls') gets sigma = 0 and vg_soil = v_w whatever
    // its wall neighbours give the normal, so its scan is skipped too; the test reads indices
    // only, no positions.
    if (reach && soil_only) {
      const int soil = P.soil_begin();
      bool any = false;
      auto soil_in = [&](int begin, int end) GEOSPH_INLINE_LAMBDA {
        for (int s = begin; s < end; ++s) any |= grid.sorted(s) >= soil;
      };
      grid.for_each_range(x_w, soil_in);
      reach = any;
    }
    if (reach)
      grid.for_each_neighbour(x_w, w, [&](int j, const Vec<D>& r_wj, Real r) GEOSPH_INLINE_LAMBDA {
        const int kind_j = P.kind(j);
        if (kind_j == int(Kind::Wall)) {
          if (!wall_normal) return;
          // the wall's geometric volume, not m / rho: this pass writes the walls' rho
          const Real V_j = P.m(j) / walls(P.mat(j)).rho_ref;
          sumGradWall += (V_j * prm.kernel.dWdr_over_r(r)) * r_wj;
          return;
        }
        const Real W = prm.kernel.W(r);
        // soil and water in one case: each phase mirrors its own velocity (vg water, vg_soil soil)
        if (porous && kind_j == int(Kind::Soil)) {
          sumWallS += W;
          sumVWS += W * load<D>(P.v, j);
        } else {
          sumWall += W;
          sumVW += W * load<D>(P.v, j);
        }
        if (wall_normal) sumGrad += (P.m(j) / P.rho(j) * prm.kernel.dWdr_over_r(r)) * r_wj;
        if (kind_j == int(Kind::Fluid)) {
          // the true water density: rho~ / n in a coupled case
          const Real rho_j = porous ? P.rho(j) / P.porosity(j) : P.rho(j);
          sumW += W;
          sumPW += P.p(j) * W;
          sumRhoRW += (rho_j * W) * r_wj;
        } else {
          // effective stress: under water the soil weighs its buoyant density rho (1 - wet rho_w /
          // rho_g)
          const Real rho_j =
              porous ? P.rho(j) * (Real(1) - P.wet(j) * soils(P.mat(j)).buoyancy_ratio) : P.rho(j);
          sumWs += W;
          sumSigW = sumSigW + W * load_tensor(P.sigma, j);
          sumRhoRWs += (rho_j * W) * r_wj;
        }
      });
    const Vec<D> g_rel = prm.gravity - load<D>(P.a, w);
    if (wm.fluid >= 0 && !soil_only) {
      Real p_w = 0;
      if (sumW > Real(0)) {
        p_w = (sumPW + dot(g_rel, sumRhoRW)) / sumW;
        if (p_w < Real(0)) p_w = 0;
      }
      P.p(w) = p_w;
      P.rho(w) = tait_density(fluids(wm.fluid), p_w);
    }
    if (P.soil_fields) {
      // soil: Shepard mean of the soil stress plus the weight of the soil between the particles,
      // added to the mean stress (the stress analogue of the pressure term above)
      SymTensor sig = SymTensor::zero();
      if (sumWs > Real(0)) {
        const Real iw = Real(1) / sumWs;
        sig = iw * sumSigW;
        // only ever adding compression (walls below the soil carry its weight): a wall particle
        // above the soil's free surface, beside it, would otherwise get a tension rho g dy that
        // nothing balances (it drove an instability at the top corners of the at-rest column;
        // the stress analogue of the fluid's p_w >= 0)
        const Real dp_w = math::max(dot(g_rel, sumRhoRWs) * iw, Real(0));
        sig.xx -= dp_w;
        sig.yy -= dp_w;
        sig.zz -= dp_w;
      }
      store_tensor(P.sigma, w, sig);
    }
    if (!soil_only)
      store<D>(P.vg, w, ghost_velocity(wm, v_w, sumWall, sumVW, sumGradWall, sumGrad));
    if (porous)
      store<D>(P.vg_soil, w, ghost_velocity(wm, v_w, sumWallS, sumVWS, sumGradWall, sumGrad));
  }

  KOKKOS_INLINE_FUNCTION Vec<D> ghost_velocity(const WallMaterial& wm, const Vec<D>& v_w,
                                               Real sumWall, const Vec<D>& sumVW,
                                               const Vec<D>& sumGradWall,
                                               const Vec<D>& sumGrad) const {
    const Vec<D> vt = sumWall > Real(0) ? (Real(1) / sumWall) * sumVW : v_w;
    Vec<D> vg = Real(2) * v_w - vt;  // no-slip: mirrored
    if (wm.slip != WallSlip::NoSlip) {
      // free-slip and friction: the tangential velocity copied, the normal one mirrored (so soil
      // still feels the wall in its velocity gradient; friction acts as a force, soil/soil_rates)
      // The mirror is along the wall's own normal (from the wall particles around w), not the
      // direction of the soil around it: at the end of a wall, or at a body's end on a floor, the
      // soil lies obliquely, and mirroring along that direction strains the corner particles and
      // gives a body sliding on the wall a vertical ghost velocity at its ends
      // (docs/validation/friction_floor.md). A reflection does not depend on the normal's sign;
      // with too few wall neighbours to tell, the soil's direction is used.
      Vec<D> n = sumGradWall;
      const Real gw2 = dot(n, n), gs2 = dot(sumGrad, sumGrad);
      if (!(gw2 > Real(0.01) * gs2)) n = sumGrad;
      const Real n2 = dot(n, n);
      vg = vt;
      if (n2 > Real(0)) vg += (Real(2) * dot(v_w - vt, n) / n2) * n;
    }
    return vg;
  }
};

template <int D>
void extrapolate_wall_state(const Particles<D>& P, const CellGrid<D>& grid,
                            const FluidTable& fluids, const WallTable& walls,
                            const SoilTable& soils, const SphParams<D>& prm, bool soil_only) {
  if (P.n_wall <= 0) return;
  // Dynamic schedule: walls in reach of fluid or soil (the costly ones) sit in a few runs of the
  // cell order, so a static split leaves a thread waiting; each wall writes only itself.
  Kokkos::parallel_for(
      "geosph::boundary::adami_wall",
      Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>>(0, P.n_wall),
      AdamiWall<D>{typename AdamiWall<D>::Fields(P), grid, fluids, walls, soils, prm, soil_only});
}

template void extrapolate_wall_state<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&,
                                        const WallTable&, const SoilTable&, const SphParams<2>&,
                                        bool);
template void extrapolate_wall_state<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&,
                                        const WallTable&, const SoilTable&, const SphParams<3>&,
                                        bool);

}  // namespace geosph
