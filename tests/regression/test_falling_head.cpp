// Falling-head permeameter (cases/falling_head_2d.toml, issue 40 item 6: a Darcy column whose flux
// follows from the heads at its ends). Two reservoirs of width a joined along the floor by a plug
// of fixed beads, length L, height b; the head difference their levels read (gauges) must decay as
//   h_1 - h_2 = (h_1 - h_2)_0 exp(-t / tau),   tau = a L / (2 K b)   (Darcy, quasi-steady),
// fitted over 0.2-0.8 s within 5 %, while the mean level (the free water's volume) stays within
// 0.5 mm of 0.1 m.
// The pore water takes the corrected continuity ([coupling] continuity = "corrected"): with the
// mass form the head is lost where the water crosses the plug's faces and tau reads +26 % at 5 mm
// and 2.5 mm alike (docs/validation/saturated_soil.md).
// Measured (dp = 2.5 mm, 16 rows in the plug): tau +0.90 % (K -0.89 %), mean level within 0.31 mm;
// at 5 mm -7.5 % and at 2 mm -0.0 %. About 45 s on 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "case/case.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

TEST(Seepage, FallingHead) {
  const std::string file = std::string(GEOSPH_SOURCE_DIR) + "/cases/falling_head_2d.toml";
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/seepage_falling_head";
  opt.quiet = true;
  const RunResult r = run_case(load_case(file, {}), opt);
  ASSERT_EQ(r.status, 0);
  ASSERT_EQ(r.probe_names.size(), 2u);
  const double a = 0.05, L = 0.1, b = 0.04, g = 9.81, rho_w = 1000, mu = 1e-3, n0 = 0.4,
               d = 1.5e-3;
  const double K = n0 * n0 * n0 * d * d / (150 * (1 - n0) * (1 - n0)) * rho_w * g / mu;
  const double tau = a * L / (2 * K * b), mean0 = 0.1;
  // least squares of ln(h_1 - h_2) against t over [0.2, 0.8] s (the start's transient excluded)
  double n = 0, st = 0, sl = 0, stt = 0, stl = 0, worst_mean = 0;
  for (const auto& row : r.probes) {
    const double t = row[0], h1 = row[1], h2 = row[2];
    if (t < 0.2 - 1e-9) continue;
    ASSERT_GT(h1 - h2, 0) << "t = " << t;
    const double l = std::log(h1 - h2);
    n += 1, st += t, sl += l, stt += t * t, stl += t * l;
    worst_mean = std::max(worst_mean, std::fabs(0.5 * (h1 + h2) - mean0));
  }
  ASSERT_GT(n, 50);
  const double slope = (n * stl - st * sl) / (n * stt - st * st), tau_m = -1 / slope;
  std::printf("falling head: tau = %.4g s (a L / (2 K b) = %.4g s, %+.2f %%; K from it %+.2f %%), "
              "mean level within %.2f mm of %.3f m\n",
              tau_m, tau, 100 * (tau_m / tau - 1), 100 * (tau / tau_m - 1), 1e3 * worst_mean, mean0);
  EXPECT_NEAR(tau_m / tau, 1, 0.05);
  EXPECT_LT(worst_mean, 5e-4);
}

}  // namespace
}  // namespace geosph
