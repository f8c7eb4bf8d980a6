#include "integrate/predictor_corrector.hpp"

#include "sph/tait_eos.hpp"

namespace geosph {
namespace {

template <int D>
KOKKOS_INLINE_FUNCTION Real wrap(const CellGrid<D>& g, int d, Real x) {
  if (g.periodic[d]) {
    if (x < g.lo[d]) x += g.length[d];
    else if (x >= g.lo[d] + g.length[d]) x -= g.length[d];
  }
  return x;
}

}  // namespace

template <int D>
void predict(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids, Real dt) {
  if (P.fluid_end() <= P.fluid_begin()) return;
  const Particles<D> Q = P;
  const CellGrid<D> g = grid;
  const Real half = Real(0.5) * dt;
  Kokkos::parallel_for(
      "geosph::integrate::predict", Kokkos::RangePolicy<>(P.fluid_begin(), P.fluid_end()),
      KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < D; ++d) {
          const Real x = Q.x(i, d), v = Q.v(i, d);
          Q.x0(i, d) = x;
          Q.v0(i, d) = v;
          Q.x(i, d) = wrap(g, d, x + half * v);
          Q.v(i, d) = v + half * Q.a(i, d);
        }
        const Real rho = Q.rho(i);
        Q.rho0(i) = rho;
        Q.rho(i) = rho + half * Q.drho(i);
        Q.p(i) = tait_pressure(fluids(Q.mat(i)), Q.rho(i));
      });
}

template <int D>
void correct(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids, Real dt) {
  if (P.fluid_end() <= P.fluid_begin()) return;
  const Particles<D> Q = P;
  const CellGrid<D> g = grid;
  Kokkos::parallel_for(
      "geosph::integrate::correct", Kokkos::RangePolicy<>(P.fluid_begin(), P.fluid_end()),
      KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < D; ++d) {
          Q.x(i, d) = wrap(g, d, Q.x0(i, d) + dt * Q.v(i, d));
          Q.v(i, d) = Q.v0(i, d) + dt * Q.a(i, d);
        }
        Q.rho(i) = Q.rho0(i) + dt * Q.drho(i);
        Q.p(i) = tait_pressure(fluids(Q.mat(i)), Q.rho(i));
      });
}

template <int D>
void update_fluid_pressure(const Particles<D>& P, const FluidTable& fluids) {
  if (P.fluid_end() <= P.fluid_begin()) return;
  auto rho = P.rho, p = P.p;
  auto mat = P.mat;
  Kokkos::parallel_for(
      "geosph::integrate::pressure", Kokkos::RangePolicy<>(P.fluid_begin(), P.fluid_end()),
      KOKKOS_LAMBDA(int i) { p(i) = tait_pressure(fluids(mat(i)), rho(i)); });
}

template void predict<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&, Real);
template void predict<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&, Real);
template void correct<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&, Real);
template void correct<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&, Real);
template void update_fluid_pressure<2>(const Particles<2>&, const FluidTable&);
template void update_fluid_pressure<3>(const Particles<3>&, const FluidTable&);

}  // namespace geosph
