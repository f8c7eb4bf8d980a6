// Submerged slope (cases/submerged_slope_2d.toml, issue 13 test 5): a cohesionless layer of beads
// (psi = 0) on a rough slope under still water. Buoyancy lowers the driving and the resisting
// weight alike, so the slope holds or moves at the dry angle, which for plane-strain
// Drucker-Prager with psi = 0 is phi* = atan(3 alpha_phi) (steady simple shear has no plastic
// normal strain: tau / sigma'_n = 3 alpha_phi = 0.421, phi* = 22.8 deg for phi = 25.7 deg), not
// phi. Criterion (the finite slope's ends slump either way, so the middle third stands for the
// infinite slope): the middle third's mean displacement along the slope over 0.6-0.8 s, well
// after the gravity ramp and the damping have ended (0.25 s):
//   holds at phi* - 2 deg: it creeps less than 0.5 mm (2.5 mm/s, 2.5 % of the layer's thickness
//   T = 2 cm): the drained settling, slowed by the pore water's drag (dry, the same slope is at
//   rest by 0.7 s);
//   moves at phi* + 2 deg: it slides more than 2 mm (10 mm/s, 10 % of T).
// Measured: 0.40 and 2.26 mm (docs/validation/saturated_soil.md). dp = 4 mm (T = 5 dp), to 0.8 s:
// about 1 min for both angles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"
#include "support/run_snapshots.hpp"

namespace geosph {
namespace {

constexpr double pi = 3.14159265358979323846;

// Mean along-slope displacement of the middle third (by reference position along the slope).
double middle_third_displacement(const SnapshotData& s, double angle) {
  const double tx = std::cos(angle), ty = -std::sin(angle);
  std::vector<double> along;
  const auto &X = s.reference(), &x = s.x();
  const auto& kind = s.kind();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (kind[i] == int(Kind::Soil)) along.push_back(X[3 * i] * tx + X[3 * i + 1] * ty);
  std::vector<double> sorted = along;
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[sorted.size() / 3], hi = sorted[2 * sorted.size() / 3];
  double u = 0;
  int n = 0, k = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (kind[i] != int(Kind::Soil)) continue;
    const double a = along[k++];
    if (a < lo || a > hi) continue;
    u += (x[3 * i] - X[3 * i]) * tx + (x[3 * i + 1] - X[3 * i + 1]) * ty;
    ++n;
  }
  return n ? u / n : 0;
}

struct SlopeRun {
  std::vector<double> t, u;  // per snapshot
};

SlopeRun run_slope(double angle_deg, const std::string& tag) {
  char ang[32];
  std::snprintf(ang, sizeof ang, "geometry.Ang=%.4f", angle_deg);
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_slope_2d.toml",
                           {ang, "dp=0.004", "time.end=0.8", "time.output_every=0.05"});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/submerged_slope_" + tag;
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  EXPECT_EQ(r.status, 0);
  SlopeRun out;
  for_each_run_snapshot(opt.out_dir, 0, [&](const SnapshotData& s) {
    out.t.push_back(s.time);
    out.u.push_back(middle_third_displacement(s, angle_deg * pi / 180));
  });
  return out;
}

// Displacement of the middle third between the snapshots nearest t0 and t1.
double moved(const SlopeRun& r, double t0, double t1) {
  auto at = [&r](double t) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (std::fabs(r.t[k] - t) < std::fabs(r.t[best] - t)) best = k;
    return r.u[best];
  };
  return at(t1) - at(t0);
}

TEST(SubmergedSlope, HoldsBelowAndMovesAboveTheDruckerPragerAngle) {
  const double phi = 25.7 * pi / 180, t = std::tan(phi);
  const double phi_star = std::atan(3 * t / std::sqrt(9 + 12 * t * t)) * 180 / pi;
  ASSERT_NEAR(phi_star, 22.8, 0.05);
  const SlopeRun below = run_slope(phi_star - 2, "below"), above = run_slope(phi_star + 2, "above");
  ASSERT_GE(below.t.size(), 16u);
  ASSERT_GE(above.t.size(), 16u);
  const double creep = moved(below, 0.6, 0.8), creep_first = moved(below, 0.6, 0.7), creep_last = moved(below, 0.7, 0.8);
  const double slide = moved(above, 0.6, 0.8);
  std::printf("submerged slope: phi* = %.2f deg; at phi* - 2 the middle third moves %.3f mm over 0.6-0.8 s "
              "(%.3f then %.3f mm), %.3f mm in all; at phi* + 2 it moves %.3f mm over 0.6-0.8 s, %.3f mm in all\n",
              phi_star, 1e3 * creep, 1e3 * creep_first, 1e3 * creep_last, 1e3 * below.u.back(), 1e3 * slide,
              1e3 * above.u.back());
  EXPECT_LT(creep, 0.5e-3) << "the slope below phi* must hold";
  EXPECT_GT(slide, 2e-3) << "the slope above phi* must move";
}

}  // namespace
}  // namespace geosph
