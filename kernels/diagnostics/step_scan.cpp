#include "diagnostics/step_scan.hpp"

#include <climits>

namespace geosph {

template <int D>
StepScan scan_fluid(const Particles<D>& P, const CellGrid<D>& grid) {
  StepScan s;
  if (P.fluid_end() <= P.fluid_begin()) return s;
  auto x = P.x, v = P.v, a = P.a;
  auto rho = P.rho;
  const CellGrid<D> g = grid;
  const Kokkos::RangePolicy<> range(P.fluid_begin(), P.fluid_end());
  Real v2 = 0, a2 = 0;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::max_speed", range,
      KOKKOS_LAMBDA(int i, Real& m) {
        Real s2 = 0;
        for (int d = 0; d < D; ++d) s2 += v(i, d) * v(i, d);
        if (s2 > m) m = s2;
      },
      Kokkos::Max<Real>(v2));
  Kokkos::parallel_reduce(
      "geosph::diagnostics::max_acceleration", range,
      KOKKOS_LAMBDA(int i, Real& m) {
        Real s2 = 0;
        for (int d = 0; d < D; ++d) s2 += a(i, d) * a(i, d);
        if (s2 > m) m = s2;
      },
      Kokkos::Max<Real>(a2));
  int bad = INT_MAX;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::first_bad", range,
      KOKKOS_LAMBDA(int i, int& first) {
        bool ok = math::isfinite(rho(i)) && rho(i) > Real(0);
        for (int d = 0; d < D; ++d) {
          ok = ok && math::isfinite(x(i, d)) && math::isfinite(v(i, d)) && math::isfinite(a(i, d));
          if (!g.periodic[d]) ok = ok && x(i, d) >= g.lo[d] && x(i, d) <= g.lo[d] + g.length[d];
        }
        if (!ok && i < first) first = i;
      },
      Kokkos::Min<int>(bad));
  s.v_max = math::sqrt(v2);
  s.a_max = math::sqrt(a2);
  s.bad = (bad == INT_MAX) ? -1 : bad;
  return s;
}

template StepScan scan_fluid<2>(const Particles<2>&, const CellGrid<2>&);
template StepScan scan_fluid<3>(const Particles<3>&, const CellGrid<3>&);

}  // namespace geosph
