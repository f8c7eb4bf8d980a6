#include "diagnostics/step_scan.hpp"

#include <climits>

namespace geosph {
namespace {

// The step's one pass over the state: largest squared speed and acceleration of soil and fluid,
// the first bad particle (walls included when they move) and the largest squared displacement
// since the Verlet rows' build. An array reduction of doubles (max, max, min, max), which Kokkos
// 3.4 and 4.x both take; indices stay exact in a double.
template <int D>
struct StepScanPass {
  using value_type = double[];
  unsigned value_count = 4;
  VectorView<D> x, x_list, v, a;
  ScalarView rho;
  CellGrid<D> g;
  int first_moving;  // soil_begin: speeds are of soil and fluid only

  KOKKOS_INLINE_FUNCTION void init(double* s) const {
    s[0] = 0;
    s[1] = 0;
    s[2] = double(INT_MAX);
    s[3] = 0;
  }
  // Kokkos 3.4 joins through volatile pointers, 4.x through plain ones: one merge for both
  template <class T>
  KOKKOS_INLINE_FUNCTION static void merge(T* s, const T* o) {
    s[0] = o[0] > s[0] ? o[0] : s[0];
    s[1] = o[1] > s[1] ? o[1] : s[1];
    s[2] = o[2] < s[2] ? o[2] : s[2];
    s[3] = o[3] > s[3] ? o[3] : s[3];
  }
  KOKKOS_INLINE_FUNCTION void join(double* s, const double* o) const { merge(s, o); }
  KOKKOS_INLINE_FUNCTION void join(volatile double* s, const volatile double* o) const {
    merge(s, o);
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, double* s) const {
    bool ok = math::isfinite(rho(i)) && rho(i) > Real(0);
    Real v2 = 0, a2 = 0;
    Vec<D> moved;
    for (int d = 0; d < D; ++d) {
      moved[d] = x(i, d) - x_list(i, d);
      ok = ok && math::isfinite(x(i, d)) && math::isfinite(v(i, d)) && math::isfinite(a(i, d));
      if (!g.periodic[d]) ok = ok && x(i, d) >= g.lo[d] && x(i, d) <= g.lo[d] + g.length[d];
      v2 += v(i, d) * v(i, d);
      a2 += a(i, d) * a(i, d);
    }
    if (i >= first_moving) {
      if (double(v2) > s[0]) s[0] = double(v2);
      if (double(a2) > s[1]) s[1] = double(a2);
    }
    if (!ok && double(i) < s[2]) s[2] = double(i);
    g.minimum_image(moved);
    const double m2 = double(dot(moved, moved));
    if (m2 > s[3]) s[3] = m2;
  }
};

}  // namespace

template <int D>
StepScan scan_particles(const Particles<D>& P, const CellGrid<D>& grid, bool moving_walls) {
  StepScan s;
  if (P.n <= P.soil_begin()) return s;
  double out[4];
  const StepScanPass<D> pass{4, P.x, P.x_list, P.v, P.a, P.rho, grid, P.soil_begin()};
  Kokkos::parallel_reduce("geosph::diagnostics::step_scan",
                          Kokkos::RangePolicy<>(moving_walls ? 0 : P.soil_begin(), P.fluid_end()),
                          pass, out);
  s.v_max = math::sqrt(Real(out[0]));
  s.a_max = math::sqrt(Real(out[1]));
  s.bad = out[2] >= double(INT_MAX) ? -1 : int(out[2]);
  s.moved_max = math::sqrt(Real(out[3]));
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
          finite = finite && math::isfinite(x(i, d)) && math::isfinite(v(i, d)) &&
                   math::isfinite(a(i, d));
          if (!g.periodic[d])
            outside = outside || x(i, d) < g.lo[d] || x(i, d) > g.lo[d] + g.length[d];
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
