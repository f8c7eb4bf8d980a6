#include "geometry/fill.hpp"

#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace geosph {
namespace {

// Lattice points min + (i + 1/2) dp inside [min, max), calling f(point).
template <class F>
void lattice(const std::vector<double>& lo, const std::vector<double>& hi, double dp, int dim,
             F&& f) {
  int n[3] = {1, 1, 1};
  for (int a = 0; a < dim; ++a) n[a] = int(std::floor((hi[a] - lo[a]) / dp + 1e-9));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        std::array<double, 3> p{lo[0] + (i + 0.5) * dp, lo[1] + (j + 0.5) * dp, 0.0};
        if (dim == 3) p[2] = lo[2] + (k + 0.5) * dp;
        f(p);
      }
}

// [lattice] surface: the polyline's height at x, constant beyond its ends.
double surface_height(const std::vector<std::array<double, 2>>& s, double x) {
  if (x <= s.front()[0]) return s.front()[1];
  for (std::size_t k = 1; k < s.size(); ++k)
    if (x <= s[k][0])
      return s[k - 1][1] + (s[k][1] - s[k - 1][1]) * (x - s[k - 1][0]) / (s[k][0] - s[k - 1][0]);
  return s.back()[1];
}

// The vertical shift, within (-dp/2, dp/2], that puts a row of the lattice anchored at `base`
// (rows at base + (j + 1/2) dp) at dp/2 below the surface in the column at x. 0 without a surface.
// Regions test a shifted point at half its shift: a boundary on the plain lattice's cell faces
// (the floor) and one that follows the surface (the top, layers parallel to it) then both lie
// at least dp/4 from the tested point, so rounding decides no particle.
double column_shift(const Case& c, double base, double x) {
  if (c.lattice_surface.empty()) return 0.0;
  const double target = surface_height(c.lattice_surface, x) - 0.5 * c.dp;
  const double u = (target - base) / c.dp - 0.5;
  return (u - std::ceil(u - 0.5 - 1e-6)) * c.dp;  // a half-row tie goes up in every region alike
}

// 2D lattice over [lo, hi) whose columns follow the surface: a row more on either side, each point
// shifted, kept where keep(x, y tested at half the shift) holds (column_shift says why half).
template <class Keep, class F>
void shifted_lattice(const Case& c, std::vector<double> lo, std::vector<double> hi, Keep&& keep,
                     F&& f) {
  lo[1] -= c.dp;
  hi[1] += c.dp;
  lattice(lo, hi, c.dp, 2, [&](std::array<double, 3> p) {
    const double shift = column_shift(c, lo[1], p[0]);
    const bool in = keep(p[0], p[1] + 0.5 * shift);
    p[1] += shift;
    if (in) f(p);
  });
}

bool inside_polygon(const std::vector<std::array<double, 2>>& poly, double x, double y) {
  bool in = false;  // even-odd rule
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

int region_kind(const RegionSpec& r) { return r.is_wall ? 0 : r.is_soil ? 1 : 2; }

void fill_region(const Case& c, const RegionSpec& r, int index, int layers_default,
                 HostParticles& out) {
  const int dim = c.dimension;
  const double dp = c.dp;
  const std::size_t before = out.size();
  auto add = [&](const std::array<double, 3>& p) {
    out.x.push_back(p);
    out.kind.push_back(region_kind(r));
    out.material.push_back(r.material);
    out.region.push_back(index);
  };
  if (r.type == "box" && c.lattice_surface.empty()) {
    lattice(r.min, r.max, dp, dim, add);
  } else if (r.type == "box") {  // 2D, columns shifted
    shifted_lattice(
        c, r.min, r.max, [&](double, double y) { return y >= r.min[1] && y < r.max[1]; }, add);
  } else if (r.type == "polygon") {
    std::vector<double> lo{r.points[0][0], r.points[0][1]}, hi = lo;
    for (const auto& p : r.points)
      for (int a = 0; a < 2; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    // anchor the lattice on the bounding box (or on `origin`) so adjacent regions line up
    if (!r.origin.empty())
      for (int a = 0; a < 2; ++a)
        lo[a] = r.origin[a] + std::floor((lo[a] - r.origin[a]) / dp + 1e-9) * dp;
    auto in_polygon = [&](double x, double y) { return inside_polygon(r.points, x, y); };
    if (c.lattice_surface.empty())
      lattice(lo, hi, dp, 2, [&](const std::array<double, 3>& p) {
        if (in_polygon(p[0], p[1])) add(p);
      });
    else
      shifted_lattice(c, lo, hi, in_polygon, add);
  } else {  // tank: the shell of `layers` particles around the interior box
    const int L = r.layers > 0 ? r.layers : layers_default;
    std::vector<double> lo = r.min, hi = r.max;
    for (int a = 0; a < dim; ++a) {
      if (c.periodic[a]) continue;  // no walls across a periodic axis: the flow wraps there
      lo[a] -= L * dp;
      if (!(r.open_top && a == dim - 1)) hi[a] += L * dp;
    }
    // interior extent rounded to whole spacings, as the lattice sees it
    std::vector<double> in_hi(dim);
    for (int a = 0; a < dim; ++a)
      in_hi[a] = r.min[a] + std::floor((r.max[a] - r.min[a]) / dp + 1e-9) * dp;
    // shifted columns: which particles are wall is decided on the plain lattice (the floor keeps
    // its layers), then the column moves with the soil above it, so the two stay dp apart
    lattice(lo, hi, dp, dim, [&](std::array<double, 3> p) {
      bool interior = true;
      for (int a = 0; a < dim; ++a)
        if (!c.periodic[a]) interior = interior && p[a] > r.min[a] && p[a] < in_hi[a];
      if (interior) return;
      if (dim == 2) p[1] += column_shift(c, lo[1], p[0]);
      add(p);
    });
  }
  if (out.size() == before) {
    std::ostringstream s;
    s << c.file << ": region [geometry." << r.name << "] holds no particles at dp = " << dp
      << " (is it smaller than dp, or are its bounds reversed?)";
    throw InputError(s.str());
  }
}

}  // namespace

HostParticles fill_regions(const Case& c, int layers_default) {
  HostParticles out;
  for (int pass = 0; pass < 3; ++pass)  // walls, soil, fluid
    for (std::size_t k = 0; k < c.regions.size(); ++k)
      if (region_kind(c.regions[k]) == pass)
        fill_region(c, c.regions[k], int(k), layers_default, out);
  return out;
}

}  // namespace geosph
