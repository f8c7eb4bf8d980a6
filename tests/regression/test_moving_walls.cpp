// Moving walls (boundary/wall_motion.hpp).
//  - The motion laws: velocity and acceleration are the time derivatives of the displacement
//    (checked against central differences of the closed forms), continuous through the ramp's end,
//    and the translations reach the velocity / acceleration asked for.
//  - Water in a tank accelerated smoothly to A = g / 10 (cases/accelerated_tank_2d.toml): once the
//    ramp is over (t = 3 s), in the tank's frame the pressure is hydrostatic under the effective
//    gravity (-A, -g): p = rho [g (H - z) - A (x - L/2)]. A least-squares plane through the
//    pressures of the water away from the surface and the walls gives dp/dx = -rho A and
//    dp/dz = -rho g within 2 % (measured +0.4 % and +1.3 %: the still-water excess), so the free
//    surface (an isobar) slopes at -A/g within 2 % (0.9 %). The side walls' first layers carry
//    rho g eta^2 / 2 (eta: the depth at each wall particle on that plane): their sum within 2 %
//    (+1.5 %, the still-water excess again); their difference must accelerate the water (Newton:
//    the water's mass x A), within 5 % (-3.5 %): the water within 3 dp of the front wall reads 1-2 % more
//    pressure than the plane and that of the rear wall 1.5 % less, at H/60 as at H/30 and with
//    free-slip walls alike (docs/validation/moving_walls.md; not understood). Every wall particle
//    has moved by d(t) of the law.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "boundary/wall_motion.hpp"
#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

WallMotion translation(MotionLaw law, double target, double ramp) {
  WallMotion m;
  m.law = law;
  m.dir[0] = 1;
  m.target = target;
  m.ramp = ramp;
  return m;
}

// v = d', a = v' by central differences, over the ramp and past it.
void expect_consistent(const WallMotion& m, double t_end, const char* name) {
  const double h = 1e-5;
  for (double t = 0.013; t < t_end; t += 0.0371) {
    double dm, vm, am, d0, v0, a0, dp, vp, ap;
    m.state(t - h, dm, vm, am);
    m.state(t, d0, v0, a0);
    m.state(t + h, dp, vp, ap);
    const double vs = std::fabs(v0) + 1e-3, as = std::fabs(a0) + 1e-2;
    EXPECT_NEAR((dp - dm) / (2 * h), v0, 1e-6 * vs + 1e-9) << name << " v at t = " << t;
    EXPECT_NEAR((vp - vm) / (2 * h), a0, 1e-6 * as + 1e-7) << name << " a at t = " << t;
  }
}

TEST(WallMotion, LawsAreConsistentAndReachTheirTargets) {
  const WallMotion to_v = translation(MotionLaw::ToVelocity, 0.4, 0.5);
  const WallMotion to_a = translation(MotionLaw::ToAcceleration, 0.981, 2.0);
  WallMotion sine;
  sine.law = MotionLaw::Sinusoid;
  sine.dir[1] = 1;
  sine.amplitude = 0.01;
  sine.period = 0.25;
  sine.ramp = 0.5;
  sine.duration = 3.0;
  WallMotion lift = translation(MotionLaw::ToVelocity, 2.0, 0.5);  // a gate lifted out of the way
  lift.duration = 2.0;
  expect_consistent(to_v, 1.5, "to velocity");
  expect_consistent(lift, 3.0, "to velocity and back to rest");
  expect_consistent(to_a, 4.0, "to acceleration");
  expect_consistent(sine, 3.5, "sinusoid");
  double d, v, a;
  to_v.state(0, d, v, a);
  EXPECT_EQ(d, 0.0);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(a, 0.0);
  to_v.state(0.8, d, v, a);
  EXPECT_NEAR(v, 0.4, 1e-12);
  EXPECT_EQ(a, 0.0);
  EXPECT_NEAR(d, 0.4 * 0.5 / 2 + 0.4 * 0.3, 1e-12) << "half the ramp at the mean speed, then V";
  to_a.state(3.0, d, v, a);
  EXPECT_NEAR(a, 0.981, 1e-12);
  EXPECT_NEAR(v, 0.981 * (2.0 / 2 + 1.0), 1e-12);
  lift.state(1.0, d, v, a);
  EXPECT_NEAR(v, 2.0, 1e-12);
  lift.state(2.5, d, v, a);
  EXPECT_NEAR(v, 0.0, 1e-12);
  EXPECT_NEAR(a, 0.0, 1e-12);
  EXPECT_NEAR(d, 2.0 * (2.0 - 0.5), 1e-12) << "at rest after travelling V (duration - ramp)";
  sine.state(1.0, d, v, a);  // full amplitude between the ramps: d = X sin(2 pi t / T)
  EXPECT_NEAR(d, 0.01 * std::sin(2 * M_PI / 0.25), 1e-12);
  sine.state(3.0, d, v, a);
  EXPECT_EQ(d, 0.0);
  EXPECT_EQ(v, 0.0);
}

struct Plane {
  double c0, cx, cz;
};

// Least-squares p = c0 + cx x + cz z.
Plane fit_plane(const std::vector<double>& x, const std::vector<double>& z, const std::vector<double>& p) {
  double S[3][4] = {};
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double b[3] = {1, x[k], z[k]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) S[i][j] += b[i] * b[j];
      S[i][3] += b[i] * p[k];
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double piv = S[i][i];
    for (int j = 0; j < 4; ++j) S[i][j] /= piv;
    for (int e = 0; e < 3; ++e)
      if (e != i) {
        const double f = S[e][i];
        for (int j = 0; j < 4; ++j) S[e][j] -= f * S[i][j];
      }
  }
  return {S[0][3], S[1][3], S[2][3]};
}

TEST(MovingWalls, AcceleratedTankIsHydrostaticInItsFrame) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/accelerated_tank_2d.toml", {});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/accelerated_tank";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  const SnapshotData first = read_snapshot(opt.out_dir + "/particles_000000.h5");
  const SnapshotData last = read_snapshot(r.last_snapshot);
  ASSERT_EQ(c.motions.size(), 1u);
  const double A = c.motions[0].target, g = 9.81, rho = 1000, L = 0.3, dp = c.dp;
  WallMotion law = translation(MotionLaw::ToAcceleration, A, c.motions[0].ramp);
  double d, v, a;
  law.state(last.time, d, v, a);

  // Walls: moved by d, every one (their x extent), and none vertically.
  double lo0 = 1e9, lo1 = 1e9, hi0 = -1e9, hi1 = -1e9, ylo0 = 1e9, ylo1 = 1e9;
  for (std::size_t k = 0; k < first.size(); ++k)
    if (first.kind()[k] == int(Kind::Wall)) {
      lo0 = std::min(lo0, double(first.x()[3 * k]));
      hi0 = std::max(hi0, double(first.x()[3 * k]));
      ylo0 = std::min(ylo0, double(first.x()[3 * k + 1]));
    }
  for (std::size_t k = 0; k < last.size(); ++k)
    if (last.kind()[k] == int(Kind::Wall)) {
      lo1 = std::min(lo1, double(last.x()[3 * k]));
      hi1 = std::max(hi1, double(last.x()[3 * k]));
      ylo1 = std::min(ylo1, double(last.x()[3 * k + 1]));
    }
  const double tol_x = sizeof(Real) == 4 ? 1e-5 : 1e-9;
  EXPECT_NEAR(lo1 - lo0, d, tol_x * (1 + d));
  EXPECT_NEAR(hi1 - hi0, d, tol_x * (1 + d));
  EXPECT_EQ(ylo1, ylo0);

  // Water: the pressure plane in the tank frame, away from the surface and the walls.
  std::vector<double> xs, zs, ps;
  double volume = 0, mass = 0;
  for (std::size_t k = 0; k < last.size(); ++k) {
    if (last.kind()[k] != int(Kind::Fluid)) continue;
    volume += double(last.m()[k]) / double(last.rho()[k]);
    mass += last.m()[k];
    const double x = double(last.x()[3 * k]) - d, z = last.x()[3 * k + 1];
    xs.push_back(x);
    zs.push_back(z);
    ps.push_back(last.p()[k]);
  }
  const double H = volume / L;  // mean depth: the surface plane passes through (L/2, H)
  std::vector<double> xi, zi, pi;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const double eta = H - A / g * (xs[k] - L / 2);
    if (xs[k] > 3 * dp && xs[k] < L - 3 * dp && zs[k] > 3 * dp && zs[k] < eta - 3 * dp) {
      xi.push_back(xs[k]);
      zi.push_back(zs[k]);
      pi.push_back(ps[k]);
    }
  }
  const Plane f = fit_plane(xi, zi, pi);
  const double slope = f.cx / f.cz;  // dz/dx along an isobar is -cx / cz; the surface falls at -A / g
  std::printf("accelerated tank, t = %.2f s, tank moved %.4f m: dp/dx %.1f Pa/m (%+.2f %% of -rho A), dp/dz %.1f "
              "Pa/m (%+.2f %% of -rho g), surface slope %.5f (%+.2f %% of A/g) over %zu particles\n",
              last.time, d, f.cx, 100 * (f.cx / (-rho * A) - 1), f.cz, 100 * (f.cz / (-rho * g) - 1), -slope,
              100 * (slope / (A / g) - 1), pi.size());
  EXPECT_NEAR(f.cx / (-rho * A), 1.0, 0.02);
  EXPECT_NEAR(f.cz / (-rho * g), 1.0, 0.02);
  EXPECT_NEAR(slope / (A / g), 1.0, 0.02);

  // Side walls: the loads of their first layers (sum p dp over the wall particles at x = -dp/2 and
  // L + dp/2 in the tank's frame) against rho g eta^2 / 2, eta the depth at each wall particle.
  double F[2] = {0, 0}, Fx[2] = {0, 0};
  for (std::size_t k = 0; k < last.size(); ++k) {
    if (last.kind()[k] != int(Kind::Wall)) continue;
    const double x = double(last.x()[3 * k]) - d, z = last.x()[3 * k + 1];
    const int side = std::fabs(x + dp / 2) < 0.1 * dp ? 0 : std::fabs(x - L - dp / 2) < 0.1 * dp ? 1 : -1;
    if (side < 0 || z < 0) continue;
    const double eta = H - A / g * (x - L / 2);
    F[side] += last.p()[k] * dp;
    Fx[side] += std::max(rho * g * (eta - z), 0.0) * dp;
  }
  const double mass_A = mass * A;  // the force the walls' load difference must supply
  const double sum = (F[0] + F[1]) / (Fx[0] + Fx[1]), diff = (F[0] - F[1]) / mass_A;
  std::printf("accelerated tank, side walls' first layer: rear %.2f N/m (exact %.2f), front %.2f N/m (exact %.2f); "
              "sum %+.2f %% of the exact, difference %+.2f %% of the water's mass x A (%.2f N/m)\n", F[0], Fx[0], F[1], Fx[1],
              100 * (sum - 1), 100 * (diff - 1), mass_A);
  EXPECT_NEAR(sum, 1.0, 0.02) << "the walls' hydrostatic load";
  EXPECT_NEAR(diff, 1.0, 0.05) << "the walls' load difference, which accelerates the water";
}

}  // namespace
}  // namespace geosph
