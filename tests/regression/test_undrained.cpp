// Undrained oedometric compression (cases/undrained_oedometer_2d.toml, issue 13 test 7): a
// saturated sample sealed in a smooth box, its lid pressed down at 5 mm/s. Skeleton and pore
// water share the volumetric strain, so between two instants of the steady compression
//   B = du / dsigma_v = du / (du - dsigma'_v) = 1 / (1 + n M / K_w)          within 5 %
// with M = E (1 - nu) / ((1 + nu)(1 - 2 nu)) and K_w = rho_w c0^2 (Skempton 1954, oedometer),
// B = 0.5 for the case's stiffnesses. Averages over the sample's central half (both axes), from
// the snapshots at t = 0.04 and 0.08 s. Each phase against its own stiffness too, B alone holding
// if both were off by one factor: the skeleton dsigma'_v = -M eps (eps the volumetric strain from
// the lid's travel), and the pore water, whose density rises as n / (n - e) with e = v (t - 5 ms) / W
// the strain since the lid started, through its Tait law p = (rho_w c0^2 / gamma)((rho / rho_w)^gamma
// - 1): du = p(e2) - p(e1). Its tangent modulus stiffens 3 to 7 % over the window (gamma = 7), so
// the linear K_w eps / n falls 5.5 % short; printed beside it. Both phases within 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

struct Averages {
  double p = 0, syy = 0;
};

Averages central(const SnapshotData& s, double W) {
  double sp = 0, ss = 0;
  int np = 0, ns = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x()[3 * i], y = s.x()[3 * i + 1];
    if (x < 0.25 * W || x > 0.75 * W || y < 0.25 * W || y > 0.75 * W) continue;
    if (s.kind()[i] == int(Kind::Fluid)) {
      sp += s.p()[i];
      ++np;
    } else if (s.kind()[i] == int(Kind::Soil)) {
      ss += s.stress()[6 * i + 3];  // yy (Tensor6 order xx xy xz yy yz zz)
      ++ns;
    }
  }
  EXPECT_GT(np, 0);
  EXPECT_GT(ns, 0);
  return {sp / np, ss / ns};
}

TEST(Undrained, SkemptonBOfTheStiffnessesInUse) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/undrained_oedometer_2d.toml", {});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/undrained_oedometer";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  ASSERT_EQ(r.status, 0);
  const SnapshotData s1 = read_snapshot(opt.out_dir + "/particles_000001.h5");
  const SnapshotData s2 = read_snapshot(opt.out_dir + "/particles_000002.h5");
  const double W = 0.1, n = 0.4, E = 4.64e6, nu = 0.3, rho_w = 1000, c0 = 50, v = 0.005;
  const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)), Kw = rho_w * c0 * c0;
  const double B = 1 / (1 + n * M / Kw);
  const Averages a1 = central(s1, W), a2 = central(s2, W);
  const double du = a2.p - a1.p, dsv = a2.syy - a1.syy;  // dsv < 0: compression
  const double B_run = du / (du - dsv);
  const double eps = v * (s2.time - s1.time) / (W - v * (s1.time - 0.005));  // lid at full speed after its ramp
  const double gamma = 7;
  auto tait = [&](double t) {
    const double e = v * (t - 0.005) / W;
    return rho_w * c0 * c0 / gamma * (std::pow(n / (n - e), gamma) - 1);
  };
  const double du_th = tait(s2.time) - tait(s1.time);
  std::printf("undrained oedometer: du = %.1f Pa vs %.1f from the Tait law (%+.2f %%; linear K_w eps / n = %.1f), "
              "dsigma'_v = %.1f Pa vs -M eps = %.1f (%+.2f %%), B = %.4f vs %.4f (%+.2f %%)\n",
              du, du_th, 100 * (du / du_th - 1), Kw * eps / n, dsv, -M * eps, 100 * (dsv / (-M * eps) - 1), B_run, B,
              100 * (B_run / B - 1));
  EXPECT_GT(du, 0) << "the pore pressure must rise under compression";
  EXPECT_NEAR(B_run, B, 0.05 * B);
  EXPECT_NEAR(du / du_th, 1.0, 0.02) << "pore pressure against the pore water's Tait law";
  EXPECT_NEAR(dsv / (-M * eps), 1.0, 0.02) << "effective vertical stress against -M eps";
}

}  // namespace
}  // namespace geosph
