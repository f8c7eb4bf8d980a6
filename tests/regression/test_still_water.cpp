// Still water (cases/still_water_2d.toml, H/dp = 30): after 1 s of settling the pressure matches
// rho g (H - z) within 2 % below the top two layers (row averages), spurious speeds stay under
// 1 % of sqrt(g H), and the water's volume sum m / rho is the one that mass conservation, the Tait
// law and hydrostatics fix: a column of mass M over the tank's width W holds, per unit depth,
//   V = (1 / g) int_0^{p_b} dp / rho(p) = W B / (g rho0) [(1 + u)^(1 - 1/gamma) - 1] / (1 - 1/gamma),
// u = p_b / B, p_b = g M / W (its weight), B = c0^2 rho0 / gamma: 0.25 % below the geometric
// volume M / rho0 at this c0. Within 0.02 % of V (measured 0.003 %; a continuity or density-diffusion term that
// does not conserve volume, or walls that let water in or out of the kernel, drift it).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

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

  const double H = 0.3, W = 0.3, g = 9.81, rho0 = 1000, gamma = 7, dp = c.dp;
  // c0 as the run derived it (case.toml's [derived] sound_speed)
  std::ifstream resolved(opt.out_dir + "/case.toml");
  std::stringstream text;
  text << resolved.rdbuf();
  std::smatch m;
  const std::string t = text.str();
  ASSERT_TRUE(std::regex_search(t, m, std::regex("sound_speed = \\[ ([0-9.eE+-]+) \\]"))) << "no c0 in case.toml";
  const double c0 = std::stod(m[1]), B = c0 * c0 * rho0 / gamma;
  auto volume = [](const SnapshotData& s, double& mass) {
    double v = 0;
    mass = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind()[i] == int(Kind::Fluid)) {
        v += double(s.m()[i]) / double(s.rho()[i]);
        mass += s.m()[i];
      }
    return v;
  };
  double M = 0, M1 = 0;
  const double V0 = volume(first, M), V1 = volume(last, M1);
  const double u = g * M / W / B, e = 1 - 1 / gamma;
  const double V_expect = W * B / (g * rho0) * (std::pow(1 + u, e) - 1) / e;
  std::printf("still water: volume sum m/rho %.6e m^2 at t = 0, %.6e at t = 1 s; hydrostatic Tait column %.6e "
              "(%+.3f %%, %+.3f %%); geometric M / rho0 %.6e\n", V0, V1, V_expect, 100 * (V0 / V_expect - 1),
              100 * (V1 / V_expect - 1), M / rho0);
  EXPECT_NEAR(V1 / V_expect, 1.0, 2e-4);
  EXPECT_NEAR(V0 / V_expect, 1.0, 2e-4) << "the initial hydrostatic state";

  // Row-averaged pressure against rho g (H - z), rows below the top two layers.
  std::map<int, std::pair<double, int>> rows;
  double vmax = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind()[i] != int(Kind::Fluid)) continue;
    const double z = last.x()[3 * i + 1];
    vmax = std::max(vmax, std::hypot(double(last.v()[3 * i]), double(last.v()[3 * i + 1])));
    const int row = int(std::floor(z / dp));
    rows[row].first += last.p()[i];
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
