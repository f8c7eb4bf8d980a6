// Soil at rest (cases/soil_at_rest_2d.toml): a laterally confined elastic column loaded from zero
// stress by the gravity ramp, at nu = 0.2 and nu = 0.4, compared with sigma_v = rho g depth and
// K0 = nu / (1 - nu) at depths 0.15-0.34 m (of 0.4), columns 0.2-0.8 of the width: the issue's
// 3 % (sigma_v) and 5 % (K0). Run at dp = H/80: the sigma_v excess is a wall error of first order
// in dp (worst row at nu = 0.3: 12.9 % at H/20, 5.0 % at H/40, 2.2 % at H/80; docs/validation/soil.md),
// so coarser spacings do not meet 3 %. Row averages over the interior columns; depth from each
// particle's reference position (the soil above it is the soil that was above it: mass is
// conserved), so settlement does not blur the comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

void check_at_rest(double nu) {
  const std::string tag = nu < 0.3 ? "nu02" : "nu04";
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/soil_at_rest_2d.toml",
                           {"materials.soil.nu=" + std::to_string(nu), "dp=H/80"});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/soil_at_rest_" + tag;
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  const SnapshotData s = read_snapshot(r.last_snapshot);
  const double H = 0.4, W = 0.2, rho = 1800, g = 9.81, dp = c.dp;
  std::map<long, std::array<double, 4>> rows;  // sum sxx, sum syy, count, sum Y
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind()[i] != int(Kind::Soil)) continue;
    const double X = s.reference()[3 * i], Y = s.reference()[3 * i + 1];
    if (X < 0.2 * W || X > 0.8 * W || Y < 0.06 || Y > 0.25) continue;
    auto& row = rows[std::lround(std::floor(Y / dp))];
    row[0] += s.stress()[6 * i + 0];  // xx (Tensor6 order xx xy xz yy yz zz)
    row[1] += s.stress()[6 * i + 3];  // yy
    row[2] += 1;
    row[3] += Y;
  }
  const double K0 = nu / (1 - nu);
  double worst_v = 0, worst_k = 0;
  for (const auto& kv : rows) {
    const double Y = kv.second[3] / kv.second[2], sv = kv.second[1] / kv.second[2], sh = kv.second[0] / kv.second[2];
    const double expect = -rho * g * (H - Y);
    worst_v = std::max(worst_v, std::fabs(sv / expect - 1));
    worst_k = std::max(worst_k, std::fabs(sh / sv / K0 - 1));
    if (std::getenv("GEOSPH_VERBOSE"))
      std::printf("  depth %.3f: sigma_v %+.2f %%, K0 %+.2f %%\n", H - Y, 100 * (sv / expect - 1),
                  100 * (sh / sv / K0 - 1));
  }
  std::printf("soil at rest, nu = %.1f: %zu rows, worst sigma_v error %.2f %%, worst K0 error %.2f %% "
              "(K0 = %.4f)\n", nu, rows.size(), 100 * worst_v, 100 * worst_k, K0);
  EXPECT_GE(rows.size(), 15u);
  EXPECT_LT(worst_v, 0.03);
  EXPECT_LT(worst_k, 0.05);
}

// The geostatic initial state is exact: every soil particle of a block starts at
// sigma_v = -rho g_v (H - y) (the weight of the rows above it plus half its own) and
// sigma_h = K0 sigma_v. Checked on the sliding block (tilted gravity, dp = length / 40) and the
// column collapse (dp = width / 100): rounding x / dp to find a particle's column once merged
// neighbouring columns there, and the merged columns started at about twice the stress.
void check_geostatic(const std::string& file, const std::vector<std::string>& sets, double H, double g_v) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/" + file, sets);
  ASSERT_EQ(c.soils.size(), 1u);
  const double rho = c.soils[0].density, nu = c.soils[0].nu;
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/geostatic_" + file.substr(0, file.find('.'));
  opt.quiet = true;
  run_case(c, opt);
  const SnapshotData s = read_snapshot(opt.out_dir + "/particles_000000.h5");
  const double K0 = c.soils[0].K0 > 0 ? c.soils[0].K0 : nu / (1 - nu), scale = rho * g_v * H;
  const double tol = std::is_same<Real, float>::value ? 1e-5 : 1e-9;
  double worst = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind()[i] != int(Kind::Soil)) continue;
    const double y = s.x()[3 * i + 1], sv = -rho * g_v * (H - y);
    worst = std::max(worst, std::fabs(s.stress()[6 * i + 3] - sv) / scale);       // yy
    worst = std::max(worst, std::fabs(s.stress()[6 * i + 0] - K0 * sv) / scale);  // xx
    worst = std::max(worst, std::fabs(s.stress()[6 * i + 5] - K0 * sv) / scale);  // zz
    ++n;
  }
  std::printf("geostatic %s: %d soil particles, worst error %.1e of rho g H\n", file.c_str(), n, worst);
  EXPECT_GT(n, 100);
  EXPECT_LT(worst, tol);
}

TEST(SoilAtRest, GeostaticInitialStressIsExact) {
  const double pi = std::acos(-1.0);
  check_geostatic("sliding_block_2d.toml", {"time.end=1e-6", "geometry.theta=25"}, 0.05,
                  9.81 * std::cos(25 * pi / 180));
  check_geostatic("column_collapse_2d.toml", {"time.end=1e-6"}, 0.1, 9.81);
}

TEST(SoilAtRest, VerticalStressAndK0AtNu02) { check_at_rest(0.2); }
TEST(SoilAtRest, VerticalStressAndK0AtNu04) { check_at_rest(0.4); }

}  // namespace
}  // namespace geosph
