#include "sim/soil_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

SoilReport soil_report(const Case& c, const SnapshotData& s) {
  SoilReport r;
  const int D = s.dimension, up = D - 1;
  const double dp = c.dp;
  std::map<long long, std::pair<double, int>> columns;  // column -> (top, count)
  std::map<long long, std::vector<std::pair<double, bool>>> rows;  // reference row -> (X0, moved)
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != int(Kind::Soil)) continue;
    const double x = s.x[3 * i], y = s.x[3 * i + up];
    auto& col = columns[std::llround(std::floor(x / dp))];
    if (col.second == 0 || y > col.first) col.first = y;
    ++col.second;
    double d2 = 0;
    for (int a = 0; a < D; ++a) {
      const double d = s.x[3 * i + a] - s.reference[3 * i + a];
      d2 += d * d;
    }
    rows[std::llround(std::floor(s.reference[3 * i + up] / dp))].push_back(
        {s.reference[3 * i], d2 > 0.25 * dp * dp});
  }
  std::ostringstream p;
  p << "x,surface,particles\n" << std::setprecision(8);
  for (const auto& kv : columns)
    p << (kv.first + 0.5) * dp << "," << kv.second.first + 0.5 * dp << "," << kv.second.second << "\n";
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
      m << "; Rankine active wedge 45 + phi/2 = " << 45 + 0.5 * c.soils[0].phi << " deg";
  } else {
    m << "failure surface: none found (no rows with both moved and unmoved soil)";
  }
  r.message = m.str();
  return r;
}

}  // namespace geosph
