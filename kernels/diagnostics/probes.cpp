#include "diagnostics/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/ordered_sum.hpp"
#include "diagnostics/thickness_front.hpp"

namespace geosph {

// Shepard mean at x of value(j) over the neighbours of one kind: sum value W V / sum W V (0 where
// there are none). The pressure and the stress probes differ only in kind and value.
template <int D, class Value>
KOKKOS_INLINE_FUNCTION Real shepard_mean(const Particles<D>& P, const CellGrid<D>& g,
                                         const SmoothingKernel<D>& W, const Vec<D>& x, Kind kind,
                                         const Value& value) {
  Real num = 0, den = 0;
  g.for_each_neighbour(x, -1, [&](int j, const Vec<D>&, Real r) {
    if (P.kind(j) != int(kind)) return;
    const Real wv = W.W(r) * P.m(j) / P.rho(j);
    num += value(j) * wv;
    den += wv;
  });
  return den > Real(0) ? num / den : Real(0);
}

template <int D>
void probe_pressure(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                    const VectorView<D>& points, const ScalarView& out) {
  const int n = int(points.extent(0));
  if (n == 0) return;
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  Kokkos::parallel_for(
      "geosph::diagnostics::probe_pressure", Kokkos::RangePolicy<>(0, n), KOKKOS_LAMBDA(int k) {
        out(k) =
            shepard_mean(Pc, g, W, load<D>(points, k), Kind::Fluid, [&](int j) { return Pc.p(j); });
      });
}

template <int D>
void probe_stress(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                  const VectorView<D>& points, const IntView& components, const ScalarView& out) {
  const int n = int(points.extent(0));
  if (n == 0) return;
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  Kokkos::parallel_for(
      "geosph::diagnostics::probe_stress", Kokkos::RangePolicy<>(0, n), KOKKOS_LAMBDA(int k) {
        const int c = components(k);
        out(k) = shepard_mean(Pc, g, W, load<D>(points, k), Kind::Soil,
                              [&](int j) { return Pc.sigma(j, c); });
      });
}

template <int D>
Real max_coordinate(const Particles<D>& P, int begin, int end, int axis) {
  Real best = -std::numeric_limits<Real>::infinity();
  if (end <= begin) return best;
  auto x = P.x;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::max_coordinate", Kokkos::RangePolicy<>(begin, end),
      KOKKOS_LAMBDA(int i, Real& m) {
        if (x(i, axis) > m) m = x(i, axis);
      },
      Kokkos::Max<Real>(best));
  return best;
}

namespace detail {
template <int D>
KOKKOS_INLINE_FUNCTION Real soil_fill(const Particles<D>& P, const CellGrid<D>& g,
                                      const SmoothingKernel<D>& W, int i, const Vec<D>& xi) {
  Real fill = W.W(Real(0)) * P.m(i) / P.rho(i);
  g.for_each_neighbour(xi, i, [&](int j, const Vec<D>&, Real r) {
    if (P.kind(j) == int(Kind::Soil)) fill += W.W(r) * P.m(j) / P.rho(j);
  });
  return fill;
}
}  // namespace detail

template <int D>
Real kinetic_energy_bulk(const Particles<D>& P, const CellGrid<D>& grid,
                         const SmoothingKernel<D>& W, Real min_fill) {
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  return Real(ordered_sum(
      "geosph::diagnostics::kinetic_energy_bulk", P.soil_begin(), P.soil_end(),
      KOKKOS_LAMBDA(int i) {
        const Vec<D> xi = load<D>(Pc.x, i);
        if (detail::soil_fill(Pc, g, W, i, xi) < min_fill) return Real(0);
        Real v2 = 0;
        for (int d = 0; d < D; ++d) v2 += Pc.v(i, d) * Pc.v(i, d);
        return Real(0.5) * Pc.m(i) * v2;
      }));
}

template <int D>
Real max_coordinate_bulk(const Particles<D>& P, const CellGrid<D>& grid,
                         const SmoothingKernel<D>& W, int axis, Real min_fill) {
  Real best = -std::numeric_limits<Real>::infinity();
  if (P.soil_end() <= P.soil_begin()) return best;
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::max_coordinate_bulk",
      Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
      KOKKOS_LAMBDA(int i, Real& m) {
        const Vec<D> xi = load<D>(Pc.x, i);
        if (!(xi[axis] > m)) return;
        if (detail::soil_fill(Pc, g, W, i, xi) >= min_fill) m = xi[axis];
      },
      Kokkos::Max<Real>(best));
  return best;
}

namespace probe_detail {

// Calls f(s) for every slot s of `sorted` in the cells whose index along `axis` lies in [c_lo,
// c_hi] (all cells of the other axes): one contiguous range per row along axis 0.
template <int D, class F>
KOKKOS_INLINE_FUNCTION void for_each_in_columns(const CellGrid<D>& g, int axis, int c_lo, int c_hi,
                                                F&& f) {
  int rows = 1;
  for (int a = 1; a < D; ++a) rows *= g.nc[a];
  for (int r = 0; r < rows; ++r) {
    int code = r, base = 0, stride = g.nc[0];
    bool in = true;
    for (int a = 1; a < D; ++a) {
      const int c = code % g.nc[a];
      code /= g.nc[a];
      in = in && (a != axis || (c >= c_lo && c <= c_hi));
      base += c * stride;
      stride *= g.nc[a];
    }
    if (!in) continue;
    const int lo = axis == 0 ? c_lo : 0, hi = axis == 0 ? c_hi : g.nc[0] - 1;
    const int end = g.cell_start(base + hi + 1);
    for (int s = g.cell_start(base + lo); s < end; ++s) f(s);
  }
}

}  // namespace probe_detail

// The node volumes and thicknesses (thickness_front.hpp) node by node, each node gathering from
// the cell columns within delta of it; then the furthest particle that passes, the next one
// beyond it, and the interpolation between them on the host. A few thousand nodes at most, off
// the hot path like every probe.
template <int D>
Real deposit_front(const Particles<D>& P, const CellGrid<D>& grid, int axis, Real min_thickness,
                   Real window, Real across) {
  namespace tf = thickness_front;
  const Real none = -std::numeric_limits<Real>::infinity();
  if (P.soil_end() <= P.soil_begin()) return none;
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  const double delta = double(window) / tf::nodes_per_window;
  const double lo = double(g.lo[axis]), hi = lo + double(g.nc[axis]) / double(g.inv_cell[axis]);
  const long first = long(std::floor(lo / delta)) - 1,
             count = long(std::ceil(hi / delta)) + 2 - first;
  const double need = double(min_thickness) * double(window) * double(across);
  Kokkos::View<double*> node_volume("geosph::diagnostics::node_volume", count);
  Kokkos::View<double*> node_thickness("geosph::diagnostics::node_thickness", count);
  Kokkos::parallel_for(
      "geosph::diagnostics::node_volume", Kokkos::RangePolicy<>(0, count), KOKKOS_LAMBDA(long k) {
        const double xn = double(first + k) * delta;
        auto col = [&](double x) {  // clamped, not wrapped: the nodes end at the domain
          const int c = int(math::floor((x - double(g.lo[axis])) * double(g.inv_cell[axis])));
          return c < 0 ? 0 : (c >= g.nc[axis] ? g.nc[axis] - 1 : c);
        };
        double v = 0;
        probe_detail::for_each_in_columns(g, axis, col(xn - delta), col(xn + delta), [&](int s) {
          const int j = g.sorted(s);
          if (Pc.kind(j) == int(Kind::Soil))
            v += double(Pc.m(j) / Pc.rho(j)) * tf::node_share(double(Pc.x(j, axis)), xn, delta);
        });
        node_volume(k) = v;
      });
  Kokkos::parallel_for(
      "geosph::diagnostics::node_thickness", Kokkos::RangePolicy<>(0, count),
      KOKKOS_LAMBDA(long k) {
        node_thickness(k) = tf::node_thickness(node_volume.data(), count, k);
      });
  const int b0 = P.soil_begin(), b1 = P.soil_end();
  Real xa = none;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::front_last_passing", Kokkos::RangePolicy<>(b0, b1),
      KOKKOS_LAMBDA(int i, Real& m) {
        const Real x = Pc.x(i, axis);
        if (x > m && tf::at(node_thickness.data(), first, count, delta, double(x)) >= need) m = x;
      },
      Kokkos::Max<Real>(xa));
  if (!(xa > -std::numeric_limits<Real>::max()))
    return none;  // (the reducer starts from the lowest finite value)
  Real xb = std::numeric_limits<Real>::max();
  Kokkos::parallel_reduce(
      "geosph::diagnostics::front_next_beyond", Kokkos::RangePolicy<>(b0, b1),
      KOKKOS_LAMBDA(int i, Real& m) {
        const Real x = Pc.x(i, axis);
        if (x > xa && x < m) m = x;
      },
      Kokkos::Min<Real>(xb));
  if (!(xb < std::numeric_limits<Real>::max())) xb = xa;
  const auto T = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), node_thickness);
  auto t = [&](Real x) { return tf::at(T.data(), first, count, delta, double(x)); };
  return Real(tf::between(double(xa), t(xa), double(xb), t(xb), need));
}

template <int D>
Real kinetic_energy(const Particles<D>& P, int begin, int end) {
  auto v = P.v;
  auto m = P.m;
  return Real(ordered_sum(
      "geosph::diagnostics::kinetic_energy", begin, end, KOKKOS_LAMBDA(int i) {
        Real v2 = 0;
        for (int d = 0; d < D; ++d) v2 += v(i, d) * v(i, d);
        return Real(0.5) * m(i) * v2;
      }));
}

template <int D>
Real particle_volume(const Particles<D>& P, int begin, int end) {
  auto rho = P.rho;
  auto m = P.m;
  return Real(ordered_sum(
      "geosph::diagnostics::volume", begin, end, KOKKOS_LAMBDA(int i) { return m(i) / rho(i); }));
}

template <int D>
Real mean_displacement(const Particles<D>& P, const CellGrid<D>& grid, int material, const Real* lo,
                       const Real* hi, int axis, int& count) {
  const Particles<D> Pc = P;
  const CellGrid<D> g = grid;
  Vec<D> blo, bhi;
  for (int a = 0; a < D; ++a) {
    blo[a] = lo[a];
    bhi[a] = hi[a];
  }
  auto in_box = KOKKOS_LAMBDA(int i) {
    bool in = material < 0 || Pc.mat(i) == material;
    for (int a = 0; a < D; ++a) in = in && Pc.X(i, a) >= blo[a] && Pc.X(i, a) <= bhi[a];
    return in;
  };
  const double n = ordered_sum(
      "geosph::diagnostics::displacement_count", P.soil_begin(), P.soil_end(),
      KOKKOS_LAMBDA(int i) { return in_box(i) ? Real(1) : Real(0); });
  const double s = ordered_sum(
      "geosph::diagnostics::displacement", P.soil_begin(), P.soil_end(), KOKKOS_LAMBDA(int i) {
        if (!in_box(i)) return Real(0);
        Vec<D> d;
        for (int a = 0; a < D; ++a) d[a] = Pc.x(i, a) - Pc.X(i, a);
        g.minimum_image(d);
        return d[axis];
      });
  count = int(n);
  return n > 0 ? Real(s / n) : Real(0);
}

template <int D>
Real surface_elevation(const Particles<D>& P, Real at, Real half_width, Real top_offset) {
  Real best = -std::numeric_limits<Real>::infinity();
  if (P.fluid_end() <= P.fluid_begin()) return best;
  auto x = P.x;
  Kokkos::parallel_reduce(
      "geosph::diagnostics::surface", Kokkos::RangePolicy<>(P.fluid_begin(), P.fluid_end()),
      KOKKOS_LAMBDA(int i, Real& m) {
        const Real dx = x(i, 0) - at;
        if (dx < half_width && -dx < half_width && x(i, D - 1) > m) m = x(i, D - 1);
      },
      Kokkos::Max<Real>(best));
  return best + top_offset;
}

namespace probe_detail {
// The water's kernel fill sum_j V_j W at the point (base, z) (fluid particles only).
template <int D>
struct GaugeFill {
  CellGrid<D> g;
  SmoothingKernel<D> K;
  VectorView<D> x;
  ScalarView m, rho;
  IntView kind;
  Vec<D> base;
  KOKKOS_INLINE_FUNCTION Real operator()(Real z) const {
    Vec<D> q = base;
    q[D - 1] = z;
    Real f = 0;
    g.for_each_neighbour(q, -1, [&](int j, const Vec<D>&, Real r) {
      if (kind(j) == int(Kind::Fluid)) f += m(j) / rho(j) * K.W(r);
    });
    return f;
  }
};
}  // namespace probe_detail

template <int D>
Real gauge_surface(const Particles<D>& P, const CellGrid<D>& grid, const SmoothingKernel<D>& W,
                   const Real* at, Real z_lo, Real z_hi, Real step) {
  Real best = -std::numeric_limits<Real>::infinity();
  const int ns = int((z_hi - z_lo) / step);
  if (P.fluid_end() <= P.fluid_begin() || ns < 2) return best;
  probe_detail::GaugeFill<D> fill{grid, W, P.x, P.m, P.rho, P.kind, Vec<D>::zero()};
  for (int a = 0; a < D - 1; ++a) fill.base[a] = at[a];
  Kokkos::parallel_reduce(
      "geosph::diagnostics::gauge", Kokkos::RangePolicy<>(0, ns - 1),
      KOKKOS_LAMBDA(int s, Real& top) {
        const Real z0 = z_lo + s * step, f0 = fill(z0);
        if (!(f0 >= Real(0.5))) return;
        const Real f1 = fill(z0 + step);
        if (!(f1 < Real(0.5))) return;
        const Real z = z0 + step * (f0 - Real(0.5)) / (f0 - f1);
        if (z > top) top = z;
      },
      Kokkos::Max<Real>(best));
  return best >= z_lo ? best : -std::numeric_limits<Real>::infinity();
}

template void probe_pressure<2>(const Particles<2>&, const CellGrid<2>&, const SmoothingKernel<2>&,
                                const VectorView<2>&, const ScalarView&);
template void probe_pressure<3>(const Particles<3>&, const CellGrid<3>&, const SmoothingKernel<3>&,
                                const VectorView<3>&, const ScalarView&);
template void probe_stress<2>(const Particles<2>&, const CellGrid<2>&, const SmoothingKernel<2>&,
                              const VectorView<2>&, const IntView&, const ScalarView&);
template void probe_stress<3>(const Particles<3>&, const CellGrid<3>&, const SmoothingKernel<3>&,
                              const VectorView<3>&, const IntView&, const ScalarView&);
template Real max_coordinate<2>(const Particles<2>&, int, int, int);
template Real max_coordinate<3>(const Particles<3>&, int, int, int);
template Real max_coordinate_bulk<2>(const Particles<2>&, const CellGrid<2>&,
                                     const SmoothingKernel<2>&, int, Real);
template Real max_coordinate_bulk<3>(const Particles<3>&, const CellGrid<3>&,
                                     const SmoothingKernel<3>&, int, Real);
template Real deposit_front<2>(const Particles<2>&, const CellGrid<2>&, int, Real, Real, Real);
template Real deposit_front<3>(const Particles<3>&, const CellGrid<3>&, int, Real, Real, Real);
template Real kinetic_energy_bulk<2>(const Particles<2>&, const CellGrid<2>&,
                                     const SmoothingKernel<2>&, Real);
template Real kinetic_energy_bulk<3>(const Particles<3>&, const CellGrid<3>&,
                                     const SmoothingKernel<3>&, Real);
template Real kinetic_energy<2>(const Particles<2>&, int, int);
template Real kinetic_energy<3>(const Particles<3>&, int, int);
template Real particle_volume<2>(const Particles<2>&, int, int);
template Real particle_volume<3>(const Particles<3>&, int, int);
template Real mean_displacement<2>(const Particles<2>&, const CellGrid<2>&, int, const Real*,
                                   const Real*, int, int&);
template Real mean_displacement<3>(const Particles<3>&, const CellGrid<3>&, int, const Real*,
                                   const Real*, int, int&);
template Real surface_elevation<2>(const Particles<2>&, Real, Real, Real);
template Real surface_elevation<3>(const Particles<3>&, Real, Real, Real);
template Real gauge_surface<2>(const Particles<2>&, const CellGrid<2>&, const SmoothingKernel<2>&,
                               const Real*, Real, Real, Real);
template Real gauge_surface<3>(const Particles<3>&, const CellGrid<3>&, const SmoothingKernel<3>&,
                               const Real*, Real, Real, Real);

}  // namespace geosph
