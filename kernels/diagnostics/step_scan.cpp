#include "diagnostics/step_scan.hpp"

#include <climits>

namespace geosph {
namespace detail {

template <int D>
Real max_squared_norm(const char* label, const VectorView<D>& w, const Kokkos::RangePolicy<>& range) {
  Real best = 0;
  Kokkos::parallel_reduce(
      label, range,
      KOKKOS_LAMBDA(int i, Real& m) {
        Real s2 = 0;
        for (int d = 0; d < D; ++d) s2 += w(i, d) * w(i, d);
        if (s2 > m) m = s2;
      },
      Kokkos::Max<Real>(best));
  return best;
}

}  // namespace detail

template <int D>
StepScan scan_particles(const Particles<D>& P, const CellGrid<D>& grid, bool moving_walls) {
  StepScan s;
  if (P.n <= P.soil_begin()) return s;
  auto x = P.x, v = P.v, a = P.a;
  auto rho = P.rho;  // used by the first-bad scan
  const CellGrid<D> g = grid;
  const Kokkos::RangePolicy<> range(P.soil_begin(), P.fluid_end());  // soil and fluid
  const Real v2 = detail::max_squared_norm<D>("geosph::diagnostics::max_speed", P.v, range);
  const Real a2 = detail::max_squared_norm<D>("geosph::diagnostics::max_acceleration", P.a, range);
  int bad = INT_MAX;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::first_bad", Kokkos::RangePolicy<>(moving_walls ? 0 : P.soil_begin(), P.fluid_end()),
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

template <int D>
int flag_escaped(const Particles<D>& P, const CellGrid<D>& grid, const IntView& flag) {
  auto x = P.x, v = P.v, a = P.a;
  auto rho = P.rho;
  const CellGrid<D> g = grid;
  const int first = P.soil_begin();
  int count = 0;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::flag_escaped", Kokkos::RangePolicy<>(0, P.n),
      KOKKOS_LAMBDA(int i, int& c) {
        bool finite = math::isfinite(rho(i)) && rho(i) > Real(0);
        bool outside = false;
        for (int d = 0; d < D; ++d) {
          finite = finite && math::isfinite(x(i, d)) && math::isfinite(v(i, d)) && math::isfinite(a(i, d));
          if (!g.periodic[d]) outside = outside || x(i, d) < g.lo[d] || x(i, d) > g.lo[d] + g.length[d];
        }
        const int f = (i >= first && finite && outside) ? 1 : 0;
        flag(i) = f;
        c += f;
      },
      count);
  return count;
}

template StepScan scan_particles<2>(const Particles<2>&, const CellGrid<2>&, bool);
template StepScan scan_particles<3>(const Particles<3>&, const CellGrid<3>&, bool);
template int flag_escaped<2>(const Particles<2>&, const CellGrid<2>&, const IntView&);
template int flag_escaped<3>(const Particles<3>&, const CellGrid<3>&, const IntView&);

}  // namespace geosph
