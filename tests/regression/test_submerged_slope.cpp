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
// The same slope dry (the water, its material and the coupling taken out; the beads at their dry
// bulk density 1500 kg/m^3) at the same two angles and the same speeds (holds under 2.5 mm/s,
// moves over 10 mm/s): without seepage an infinite slope fails at the same angle dry and
// submerged, so the pair checks that buoyancy lowers the driving and the resisting weight alike,
// not only the friction angle. Dry, with no drag to slow it, the ends' slump reaches the middle
// third later and faster and stops by 0.65 s at phi* - 2 (4.5 mm in all), so its speeds are read
// over the run's last 0.1 s (0.7-0.8 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// The shipped case without its water: [geometry.water], [materials.water] and [coupling] left out,
// the beads' grain density, porosity and diameter replaced by their dry bulk density.
std::string dry_slope_case() {
  std::ifstream in(std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_slope_2d.toml");
  std::ostringstream out;
  std::string line;
  bool skip = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') {
      skip = line == "[geometry.water]" || line == "[materials.water]" || line == "[coupling]";
      if (!skip) out << line << "\n";
      if (line == "[materials.beads]") out << "density = 1500.0\n";  // 2500 x (1 - 0.4)
      continue;
    }
    if (skip || line.rfind("grain_density", 0) == 0 || line.rfind("porosity", 0) == 0 ||
        line.rfind("grain_diameter", 0) == 0)
      continue;
    out << line << "\n";
  }
  const std::string dir = std::string(GEOSPH_TEST_OUTPUT);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/dry_slope_2d.toml";
  std::ofstream(path) << out.str();
  return path;
}

SlopeRun run_slope(double angle_deg, const std::string& tag, bool dry = false) {
  char ang[32];
  std::snprintf(ang, sizeof ang, "geometry.Ang=%.4f", angle_deg);
  const std::string file =
      dry ? dry_slope_case() : std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_slope_2d.toml";
  const Case c = load_case(file, {ang, "dp=0.004", "time.end=0.8", "time.output_every=0.05"});
  EXPECT_EQ(c.coupling.active, !dry);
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

TEST(SubmergedSlope, DrySlopeHoldsAndMovesAtTheSameAngles) {
  const double t = std::tan(25.7 * pi / 180);
  const double phi_star = std::atan(3 * t / std::sqrt(9 + 12 * t * t)) * 180 / pi;
  const SlopeRun below = run_slope(phi_star - 2, "dry_below", true);
  const SlopeRun above = run_slope(phi_star + 2, "dry_above", true);
  ASSERT_GE(below.t.size(), 16u);
  ASSERT_GE(above.t.size(), 16u);
  const double creep = moved(below, 0.7, 0.8), slide = moved(above, 0.7, 0.8);
  std::printf("dry slope: at phi* - 2 the middle third moves %.3f mm over 0.7-0.8 s (%.3f over 0.6-0.8), %.3f mm "
              "in all; at phi* + 2 %.3f mm over 0.7-0.8 s, %.3f mm in all\n",
              1e3 * creep, 1e3 * moved(below, 0.6, 0.8), 1e3 * below.u.back(), 1e3 * slide, 1e3 * above.u.back());
  EXPECT_LT(creep, 0.25e-3) << "the dry slope below phi* must hold (under 2.5 mm/s)";
  EXPECT_GT(slide, 1e-3) << "the dry slope above phi* must move (over 10 mm/s)";
}

}  // namespace
}  // namespace geosph
