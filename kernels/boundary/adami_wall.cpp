#include "boundary/adami_wall.hpp"

#include "sph/tait_eos.hpp"

namespace geosph {

template <int D>
struct AdamiWall {
  Particles<D> P;
  CellGrid<D> grid;
  FluidTable fluids;
  WallTable walls;
  SphParams<D> prm;

  KOKKOS_INLINE_FUNCTION void operator()(int w) const {
    const Vec<D> x_w = load<D>(P.x, w);
    const Vec<D> v_w = load<D>(P.v, w);
    const WallMaterial wm = walls(P.mat(w));
    const FluidMaterial f = fluids(wm.fluid);
    Real sumW = 0, sumPW = 0;
    Vec<D> sumRhoRW = Vec<D>::zero(), sumVW = Vec<D>::zero();
    grid.for_each_neighbour(x_w, w, [&](int j, const Vec<D>& r_wj, Real r) GEOSPH_INLINE_LAMBDA {
      if (P.kind(j) != int(Kind::Fluid)) return;
      const Real W = prm.kernel.W(r);
      sumW += W;
      sumPW += P.p(j) * W;
      sumRhoRW += (P.rho(j) * W) * r_wj;
      sumVW += W * load<D>(P.v, j);
    });
    Real p_w = 0;
    Vec<D> vt = v_w;
    if (sumW > Real(0)) {
      const Vec<D> g_rel = prm.gravity - load<D>(P.a, w);
      p_w = (sumPW + dot(g_rel, sumRhoRW)) / sumW;
      if (p_w < Real(0)) p_w = 0;
      vt = (Real(1) / sumW) * sumVW;
    }
    P.p(w) = p_w;
    P.rho(w) = tait_density(f, p_w);
    const Vec<D> vg = (wm.slip == WallSlip::NoSlip) ? Real(2) * v_w - vt : vt;
    store<D>(P.vg, w, vg);
  }
};

template <int D>
void extrapolate_wall_state(const Particles<D>& P, const CellGrid<D>& grid,
                            const FluidTable& fluids, const WallTable& walls,
                            const SphParams<D>& prm) {
  if (P.n_wall <= 0) return;
  Kokkos::parallel_for("geosph::boundary::adami_wall", Kokkos::RangePolicy<>(0, P.n_wall),
                       AdamiWall<D>{P, grid, fluids, walls, prm});
}

template void extrapolate_wall_state<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&,
                                        const WallTable&, const SphParams<2>&);
template void extrapolate_wall_state<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&,
                                        const WallTable&, const SphParams<3>&);

}  // namespace geosph
