// Rolling on a plane against closed forms (issue 14 tests 2 and 3): a sliding sphere or disk
// turns to rolling at t* = 2 v0 / (7 mu g) with 5 v0 / 7 (disk: v0 / (3 mu g), 2 v0 / 3); with a
// constant rolling torque mu_r R F_n it stops after 7 v0^2 / (10 mu_r g) (disk 3 v0^2 / (4 mu_r g));
// on an incline with the EPSD rolling spring it holds iff tan(theta) <= mu_r.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "support/dem_case.hpp"

namespace geosph {
namespace {

const double pi = 3.14159265358979323846, g = 9.81;
const double R = 0.01, E = 1e8, nu = 0.3, rho = 2500;

// One grain resting on the plane (at its equilibrium overlap under gravity) moving along x at v0
// with spin w0 (about y in 3D, z in 2D), gravity tilted by theta about the other horizontal axis.
template <int D>
System<D> on_plane(const std::string& tag, double v0, double w0, const std::string& contact,
                          double theta_deg = 0) {
  const double mass = D == 3 ? rho * 4.0 / 3.0 * pi * R * R * R : rho * pi * R * R;
  const double th = theta_deg * pi / 180;
  const double Es = E / (1 - nu * nu);
  const double overlap = std::pow(mass * g * std::cos(th) / (4.0 / 3.0 * Es * std::sqrt(R)), 2.0 / 3.0);
  std::ostringstream s;
  s.precision(17);
  const double c = R - overlap;  // centre height
  if (D == 3) {
    s << "dimension = 3\ndp = " << 2 * R << "\ngravity = [" << g * std::sin(th) << ", 0.0, " << -g * std::cos(th) << "]\n"
      << "[domain]\nmin = [-2.0, -1.0, -1.0]\nmax = [2.0, 1.0, 1.0]\n"
      << "[geometry.ball]\nkind = \"grains\"\ntype = \"box\"\nmaterial = \"g\"\ndiameter = " << 2 * R << "\n"
      << "min = [" << -R << ", " << -R << ", " << c - R << "]\nmax = [" << R << ", " << R << ", " << c + R << "]\n"
      << "velocity = [" << v0 << ", 0.0, 0.0]\nspin = [0.0, " << w0 << ", 0.0]\n"
      << "[geometry.floor]\ntype = \"plane\"\nmaterial = \"rigid\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";
  } else {
    s << "dimension = 2\ndp = " << 2 * R << "\ngravity = [" << g * std::sin(th) << ", " << -g * std::cos(th) << "]\n"
      << "[domain]\nmin = [-2.0, -1.0]\nmax = [2.0, 1.0]\n"
      << "[geometry.ball]\nkind = \"grains\"\ntype = \"box\"\nmaterial = \"g\"\ndiameter = " << 2 * R << "\n"
      << "min = [" << -R << ", " << c - R << "]\nmax = [" << R << ", " << c + R << "]\n"
      << "velocity = [" << v0 << ", 0.0]\nspin = [" << w0 << "]\n"
      << "[geometry.floor]\ntype = \"plane\"\nmaterial = \"rigid\"\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\n";
  }
  s << "[materials.g]\nmodel = \"grain\"\ndensity = " << rho << "\nE = " << E << "\nnu = " << nu << "\n"
    << "[materials.rigid]\nmodel = \"grain\"\nrigid = true\n[time]\nend = 10.0\n[dem]\ndt_factor = 0.1\n"
    << "[contacts.all]\n" << (D == 2 ? "normal = \"hertz\"\n" : "") << contact;  // the closed forms' law
  System<D> sim(dem_case_from_text(tag, s.str()));
  sim.initialise();
  return sim;
}

// slip speed of the contact point: v_x - w R (3D, spin about y), v_x + w R (2D, spin about z)
template <int D>
double slip(const GrainState& s) {
  return D == 3 ? s.v[0] - s.w[1] * R : s.v[0] + s.w[2] * R;
}

template <int D>
void sliding_to_rolling(double mu) {
  const double v0 = 1.0;
  std::ostringstream k;
  k << "restitution = 0.5\nfriction = " << mu << "\n";
  System<D> sim = on_plane<D>(D == 3 ? "slide_roll_3d" : "slide_roll_2d", v0, 0.0, k.str());
  GrainReader<D> read(sim);
  const double t_expect = D == 3 ? 2 * v0 / (7 * mu * g) : v0 / (3 * mu * g);
  const double v_expect = D == 3 ? 5 * v0 / 7 : 2 * v0 / 3;
  double t_star = -1, v_star = 0, prev = slip<D>(read(0)), t_prev = 0, v_prev = v0;
  while (sim.time() < 2 * t_expect && t_star < 0) {
    const double dt = sim.next_dt();
    sim.advance(dt);
    const GrainState s = read(0);
    const double sl = slip<D>(s);
    if (sl <= 0) {  // the slip reached zero: interpolate the moment
      const double f = prev / (prev - sl);
      t_star = t_prev + f * dt;
      v_star = v_prev + f * (s.v[0] - v_prev);
    }
    prev = sl;
    t_prev = sim.time();
    v_prev = s.v[0];
  }
  ASSERT_GT(t_star, 0) << "never rolled";
  std::printf("%dD slide to roll: t* = %.5f s (closed form %.5f), v = %.5f m/s (%.5f)\n", D, t_star, t_expect, v_star, v_expect);
  EXPECT_NEAR(t_star / t_expect, 1, 0.01) << "time to rolling " << t_star << " s, expected " << t_expect;
  EXPECT_NEAR(v_star / v_expect, 1, 0.01) << "rolling speed " << v_star << ", expected " << v_expect;
  // and it then rolls on without slipping (no rolling resistance): the speed stays
  for (int k = 0; k < 200; ++k) sim.advance(sim.next_dt());
  EXPECT_NEAR(read(0).v[0] / v_expect, 1, 0.01);
}

TEST(DemRolling, SphereSlidesToRolling) { sliding_to_rolling<3>(0.3); }
TEST(DemRolling, DiskSlidesToRolling) { sliding_to_rolling<2>(0.3); }

template <int D>
void rolling_stop(double mu_r) {
  const double v0 = 0.3;
  const double w0 = D == 3 ? v0 / R : -v0 / R;  // rolling from the start
  std::ostringstream k;
  k << "restitution = 0.5\nfriction = 0.5\nrolling = \"constant_torque\"\nrolling_friction = " << mu_r << "\n";
  System<D> sim = on_plane<D>(D == 3 ? "roll_stop_3d" : "roll_stop_2d", v0, w0, k.str());
  GrainReader<D> read(sim);
  const double d_expect = D == 3 ? 7 * v0 * v0 / (10 * mu_r * g) : 3 * v0 * v0 / (4 * mu_r * g);
  const double x0 = read(0).x[0];
  double stop = -1, x_prev = x0, v_prev = v0;
  while (sim.time() < 5 && stop < 0) {
    sim.advance(sim.next_dt());
    const GrainState s = read(0);
    if (s.v[0] <= 0) stop = x_prev + (s.x[0] - x_prev) * v_prev / (v_prev - s.v[0]) - x0;
    x_prev = s.x[0];
    v_prev = s.v[0];
  }
  ASSERT_GT(stop, 0) << "never stopped";
  std::printf("%dD rolling stop: %.5f m (closed form %.5f)\n", D, stop, d_expect);
  EXPECT_NEAR(stop / d_expect, 1, 0.02) << "stopped after " << stop << " m, expected " << d_expect;
}

TEST(DemRolling, SphereStopsUnderConstantRollingTorque) { rolling_stop<3>(0.05); }
TEST(DemRolling, DiskStopsUnderConstantRollingTorque) { rolling_stop<2>(0.05); }

// EPSD rolling resistance on an incline: holds just below atan(mu_r), rolls away just above.
double incline_travel(double theta_deg, double mu_r) {
  std::ostringstream k;
  k << "restitution = 0.5\nfriction = 0.8\nrolling = \"epsd\"\nrolling_friction = " << mu_r << "\n";
  System<3> sim = on_plane<3>("incline", 0.0, 0.0, k.str(), theta_deg);
  GrainReader<3> read(sim);
  const double x0 = read(0).x[0];
  while (sim.time() < 0.5) sim.advance(sim.next_dt());
  return read(0).x[0] - x0;
}

TEST(DemRolling, SphereOnInclineHoldsIffTanThetaBelowMuR) {
  const double mu_r = 0.2, limit = std::atan(mu_r) * 180 / pi;  // 11.31 deg
  const double below = incline_travel(limit - 1.5, mu_r), above = incline_travel(limit + 1.5, mu_r);
  std::printf("incline, EPSD mu_r = %.2f: %.2f deg moved %.2e m, %.2f deg moved %.2e m (closed form %.2e)\n", mu_r,
              limit - 1.5, below, limit + 1.5, above,
              0.5 * 5.0 / 7.0 * g * (std::sin((limit + 1.5) * pi / 180) - mu_r * std::cos((limit + 1.5) * pi / 180)) * 0.25);
  EXPECT_LT(std::fabs(below), 1e-4) << "at " << limit - 1.5 << " deg it must hold (moved " << below << " m)";
  // above the limit it rolls with a = 5/7 g (sin - mu_r cos): 2.3 cm in 0.5 s at +1.5 deg
  const double th = (limit + 1.5) * pi / 180;
  const double expect = 0.5 * 5.0 / 7.0 * g * (std::sin(th) - mu_r * std::cos(th)) * 0.25;
  EXPECT_NEAR(above / expect, 1, 0.05) << "at " << limit + 1.5 << " deg it must roll away (moved " << above << " m)";
}

}  // namespace
}  // namespace geosph
