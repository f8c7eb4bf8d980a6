// Submerged soil column at rest (cases/submerged_column_2d.toml, issue 13 test 3), H/dp = 80: seed 000's beads
// under 0.1 m of water, loaded from zero stress by the gravity ramp, compared at t = 0.3 s with
// effective-stress theory away from the top and the walls (depths 0.15-0.34 m of the 0.4 m soil,
// columns 0.2-0.8 of the width, row averages):
//   pore pressure p = rho_w g (depth below the water surface)          within 2 %,
//   sigma'_v = -gamma' z, gamma' = (1 - n)(G_s - 1) gamma_w = 8829 N/m^3 within 3 %,
//   sigma'_h = K0 sigma'_v, K0 = nu / (1 - nu)                          within 5 %.
// Depth from each particle's reference position for the soil (the soil above it is the soil that
// was above it), from its current position for the water (pressure is a field, not a material).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

TEST(SubmergedColumn, EffectiveStressAndPorePressure) {
  const char* dp_env = std::getenv("GEOSPH_SUBMERGED_DP");  // e.g. soil_height/40 (3.2 % at the deepest row)
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_column_2d.toml",
                           {std::string("dp=") + (dp_env ? dp_env : "soil_height/80")});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/submerged_column";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  const SnapshotData s = read_snapshot(r.last_snapshot);
  const double H = 0.4, Hw = 0.1, W = 0.2, g = 9.81, rho_w = 1000, n0 = 0.4, Gs = 2.5, nu = 0.3, dp = c.dp;
  const double gamma_b = (1 - n0) * (Gs - 1) * rho_w * g, K0 = nu / (1 - nu);
  std::map<long, std::array<double, 4>> soil_rows;   // sum sxx, sum syy, count, sum Y
  std::map<long, std::array<double, 3>> water_rows;  // sum p, count, sum y
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x()[3 * i], y = s.x()[3 * i + 1];
    if (s.kind()[i] == int(Kind::Soil)) {
      const double X = s.reference()[3 * i], Y = s.reference()[3 * i + 1];
      if (X < 0.2 * W || X > 0.8 * W || Y < 0.06 || Y > 0.25) continue;
      auto& row = soil_rows[std::lround(std::floor(Y / dp))];
      row[0] += s.stress()[6 * i + 0];  // xx (Tensor6 order xx xy xz yy yz zz)
      row[1] += s.stress()[6 * i + 3];  // yy
      row[2] += 1;
      row[3] += Y;
    } else if (s.kind()[i] == int(Kind::Fluid)) {
      if (x < 0.2 * W || x > 0.8 * W || y < 0.06 || y > 0.25) continue;
      auto& row = water_rows[std::lround(std::floor(y / dp))];
      row[0] += s.p()[i];
      row[1] += 1;
      row[2] += y;
    }
  }
  double worst_v = 0, worst_k = 0, worst_p = 0;
  for (const auto& kv : soil_rows) {
    const double Y = kv.second[3] / kv.second[2], sv = kv.second[1] / kv.second[2], sh = kv.second[0] / kv.second[2];
    worst_v = std::max(worst_v, std::fabs(sv / (-gamma_b * (H - Y)) - 1));
    worst_k = std::max(worst_k, std::fabs(sh / sv / K0 - 1));
    if (std::getenv("GEOSPH_VERBOSE"))
      std::printf("  depth %.3f: sigma'_v %+.2f %%, K0 %+.2f %%\n", H - Y, 100 * (sv / (-gamma_b * (H - Y)) - 1),
                  100 * (sh / sv / K0 - 1));
  }
  for (const auto& kv : water_rows) {
    const double y = kv.second[2] / kv.second[1], p = kv.second[0] / kv.second[1];
    worst_p = std::max(worst_p, std::fabs(p / (rho_w * g * (H + Hw - y)) - 1));
  }
  std::printf("submerged column (dp = %.4g m): %zu soil rows, worst sigma'_v error %.2f %%, worst K0 error %.2f %%; "
              "%zu water rows, worst p error %.2f %%\n", dp, soil_rows.size(), 100 * worst_v, 100 * worst_k,
              water_rows.size(), 100 * worst_p);
  EXPECT_GE(soil_rows.size(), 7u);
  EXPECT_GE(water_rows.size(), 7u);
  EXPECT_LT(worst_p, 0.02);
  EXPECT_LT(worst_v, 0.03);
  EXPECT_LT(worst_k, 0.05);
}

}  // namespace
}  // namespace geosph
