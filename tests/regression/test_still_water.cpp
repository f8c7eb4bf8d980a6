// Still water (cases/still_water_2d.toml, H/dp = 30): after 1 s of settling the pressure matches
// rho g (H - z) within 2 % below the top two layers (row averages), spurious speeds stay under
// 1 % of sqrt(g H), and fluid mass is conserved exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

TEST(StillWater, HydrostaticPressureAfterSettling) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/still_water_2d.toml", {});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/still_water";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  const SnapshotData first = read_snapshot(opt.out_dir + "/particles_000000.h5");
  const SnapshotData last = read_snapshot(r.last_snapshot);
  ASSERT_NEAR(last.time, 1.0, 1e-3);

  const double H = 0.3, g = 9.81, rho0 = 1000, dp = c.dp;
  // Mass: same particles, same masses, bit for bit.
  double m0 = 0, m1 = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (first.kind[i] == int(Kind::Fluid)) m0 += first.m[i];
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last.kind[i] == int(Kind::Fluid)) m1 += last.m[i];
  EXPECT_EQ(m0, m1);

  // Row-averaged pressure against rho g (H - z), rows below the top two layers.
  std::map<int, std::pair<double, int>> rows;
  double vmax = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != int(Kind::Fluid)) continue;
    const double z = last.x[3 * i + 1];
    vmax = std::max(vmax, std::hypot(double(last.v[3 * i]), double(last.v[3 * i + 1])));
    const int row = int(std::floor(z / dp));
    rows[row].first += last.p[i];
    rows[row].second += 1;
  }
  double worst = 0;
  int checked = 0;
  for (const auto& kv : rows) {
    const double z = (kv.first + 0.5) * dp;
    if (z > H - 2 * dp) continue;
    const double expect = rho0 * g * (H - z), got = kv.second.first / kv.second.second;
    worst = std::max(worst, std::fabs(got - expect) / expect);
    ++checked;
  }
  std::printf("still water: worst row pressure error %.3f %% over %d rows; max speed %.2e m/s "
              "(%.3f %% of sqrt(gH))\n", 100 * worst, checked, vmax, 100 * vmax / std::sqrt(g * H));
  EXPECT_GE(checked, 25);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(vmax, 0.01 * std::sqrt(g * H));

  // The p_bottom probe (SPH interpolation near the bottom centre).
  const double zp = 2 * dp, p_expect = rho0 * g * (H - zp);
  const double p_probe = r.probes.back()[1];
  EXPECT_NEAR(p_probe, p_expect, 0.02 * p_expect);
  // Surface elevation at mid-tank stays at H within half a spacing.
  EXPECT_NEAR(r.probes.back()[2], H, 0.5 * dp);
}

}  // namespace
}  // namespace geosph
