#include "sim/soil_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "core/particles.hpp"
#include "diagnostics/thickness_front.hpp"

namespace geosph {

namespace {

// Extent of the soil's reference (initial) positions along axis a, one spacing added for the
// half spacing each particle stands for on either side.
double initial_extent(const SnapshotData& s, int a, double dp) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind()[i] != int(Kind::Soil)) continue;
    lo = std::min(lo, double(s.reference()[3 * i + a]));
    hi = std::max(hi, double(s.reference()[3 * i + a]));
  }
  return hi >= lo ? hi - lo + dp : 0;
}

// Deposit fronts at each fraction of H over a window of H / 10: the `front` probe's measure
// (diagnostics/thickness_front.hpp), its node volumes summed here particle by particle.
void deposit_fronts(const SnapshotData& s, double across, SoilReport& r) {
  namespace tf = thickness_front;
  if (!(r.initial_height > 0) || !(across > 0)) return;
  const double w = 0.1 * r.initial_height, delta = w / tf::nodes_per_window;
  std::vector<std::pair<double, double>> xv;  // (x, volume) of the soil
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind()[i] == int(Kind::Soil)) xv.push_back({s.x()[3 * i], double(s.m()[i]) / s.rho()[i]});
  if (xv.empty()) return;
  std::sort(xv.begin(), xv.end());
  const long first = long(std::floor(xv.front().first / delta)) - 1;
  const long count = long(std::floor(xv.back().first / delta)) + 2 - first;
  std::vector<double> B(std::size_t(count), 0.0), T(std::size_t(count), 0.0);
  for (const auto& [x, v] : xv) {
    const long n = long(std::floor(x / delta));
    for (long k = n; k <= n + 1; ++k)
      B[std::size_t(k - first)] += v * tf::node_share(x, double(k) * delta, delta);
  }
  for (long k = 0; k < count; ++k) T[std::size_t(k)] = tf::node_thickness(B.data(), count, k);
  auto t = [&](double x) { return tf::at(T.data(), first, count, delta, x); };
  for (int f = 0; f < SoilReport::fronts; ++f) {
    const double need = SoilReport::deposit_fractions[f] * r.initial_height * w * across;
    std::size_t a = xv.size();  // the furthest particle that passes
    while (a > 0 && !(t(xv[a - 1].first) >= need)) --a;
    if (a == 0) continue;  // -1: nowhere that thick
    const double xa = xv[a - 1].first;
    std::size_t b = a;  // the next one beyond it (particles at xa itself are not beyond)
    while (b < xv.size() && !(xv[b].first > xa)) ++b;
    const double xb = b < xv.size() ? xv[b].first : xa;
    r.deposit_front[f] = tf::between(xa, t(xa), xb, t(xb), need);
  }
}

}  // namespace

SoilReport soil_report(const Case& c, const SnapshotData& s) {
  SoilReport r;
  const int D = s.dimension, up = D - 1;
  const double dp = c.dp;
  r.initial_height = initial_extent(s, up, dp);
  // per unit depth in 2D; in 3D per unit width of the soil's initial extent across the flow
  const double across = D == 3 ? initial_extent(s, 1, dp) : 1.0;
  deposit_fronts(s, across, r);
  const double moved = 0.02 * r.initial_height;  // displacement that counts as "has moved"
  struct Column {
    double top = 0, volume = 0;
    int count = 0;
  };
  std::map<long long, Column> columns;
  std::map<long long, std::vector<std::pair<double, bool>>> rows;  // reference row -> (X0, moved)
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind()[i] != int(Kind::Soil)) continue;
    const double x = s.x()[3 * i], y = s.x()[3 * i + up];
    auto& col = columns[std::llround(std::floor(x / dp))];
    if (col.count == 0 || y > col.top) col.top = y;
    ++col.count;
    col.volume += double(s.m()[i]) / s.rho()[i];
    double d2 = 0;
    for (int a = 0; a < D; ++a) {
      const double d = s.x()[3 * i + a] - s.reference()[3 * i + a];
      d2 += d * d;
    }
    rows[std::llround(std::floor(s.reference()[3 * i + up] / dp))].push_back(
        {s.reference()[3 * i], d2 > moved * moved});
  }
  std::ostringstream p;
  p << "x,surface,particles,thickness\n" << std::setprecision(8);
  for (const auto& kv : columns)
    p << (kv.first + 0.5) * dp << "," << kv.second.top + 0.5 * dp << "," << kv.second.count << ","
      << kv.second.volume / (dp * across) << "\n";
  r.profile_csv = p.str();

  // Static-zone edge per reference row, and a least-squares line x_edge = a + b y.
  double sy = 0, sx = 0, syy = 0, sxy = 0;
  for (auto& kv : rows) {
    auto& row = kv.second;
    std::sort(row.begin(), row.end());
    std::size_t k = 0;
    while (k < row.size() && !row[k].second) ++k;
    if (k == 0 || k == row.size()) continue;  // all moved, or none: no edge in this row
    const double y = (kv.first + 0.5) * dp, xe = 0.5 * (row[k - 1].first + row[k].first);
    sy += y;
    sx += xe;
    syy += y * y;
    sxy += xe * y;
    ++r.rows;
  }
  std::ostringstream m;
  if (r.rows >= 3) {
    const double n = r.rows, b = (n * sxy - sx * sy) / (n * syy - sy * sy);
    if (b < 0) {
      r.has_failure_surface = true;
      r.failure_angle_deg = std::atan2(1.0, -b) * 180 / 3.14159265358979323846;
    }
  }
  if (r.has_failure_surface) {
    m << "failure surface: " << std::fixed << std::setprecision(1) << r.failure_angle_deg
      << " deg from the horizontal (edge of the unmoved soil over " << r.rows << " rows)";
    if (!c.soils.empty())
      m << "; shear band of Arthur et al. 45 + (phi + psi)/4 = "
        << 45 + 0.25 * (c.soils[0].phi + c.soils[0].psi)
        << " deg, between Roscoe 45 + psi/2 and Coulomb 45 + phi/2 = " << 45 + 0.5 * c.soils[0].phi
        << " deg";
  } else {
    m << "failure surface: none found (no rows with both moved and unmoved soil)";
  }
  m << "; deposit front at 1 / 5 / 10 % of H0 thick:";
  for (double f : r.deposit_front) m << " " << std::setprecision(3) << f;
  m << " m";
  r.message = m.str();
  return r;
}

}  // namespace geosph
