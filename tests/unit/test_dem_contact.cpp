// DEM contact laws against closed forms (issue 14 tests 1, 4, 5): Chung & Ooi (2011) single
// impacts against Hertz theory, the restitution coefficient returned, the oblique impact in gross
// sliding against impulse theory, the tangential history turning with a rigidly rotating pair,
// and Newton's third law over a packing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "dem/contact_table.hpp"
#include "dem/dem_kernels.hpp"
#include "support/dem_case.hpp"

namespace geosph {
namespace {

const double pi = 3.14159265358979323846;

// A grain region holding one sphere (a lattice box one diameter wide around its centre).
std::string one_grain(const std::string& name, const std::string& mat, const double c[3], double d,
                      const double v[3], int dim = 3, const double* w = nullptr) {
  std::ostringstream s;
  s.precision(17);
  auto vec = [&](const double* a, double add) {
    std::ostringstream o;
    o.precision(17);
    o << "[";
    for (int k = 0; k < dim; ++k) o << (k ? ", " : "") << a[k] + add;
    o << "]";
    return o.str();
  };
  s << "[geometry." << name << "]\nkind = \"grains\"\ntype = \"box\"\nmaterial = \"" << mat << "\"\n"
    << "diameter = " << d << "\nmin = " << vec(c, -0.5 * d) << "\nmax = " << vec(c, 0.5 * d) << "\n"
    << "velocity = " << vec(v, 0) << "\n";
  if (w) {
    if (dim == 3) s << "spin = [" << w[0] << ", " << w[1] << ", " << w[2] << "]\n";
    else s << "spin = [" << w[2] << "]\n";
  }
  return s.str();
}

std::string header(int dim, double dp, double dt, const std::string& gravity) {
  std::ostringstream s;
  s.precision(17);
  s << "dimension = " << dim << "\ndp = " << dp << "\ngravity = " << gravity << "\n"
    << "[time]\nend = 1.0\n[dem]\ndt = " << dt << "\n"
    << "[domain]\nmin = " << (dim == 3 ? "[-1.0, -1.0, -1.0]" : "[-1.0, -1.0]") << "\nmax = "
    << (dim == 3 ? "[1.0, 1.0, 1.0]" : "[1.0, 1.0]") << "\n";
  return s.str();
}

std::string material(const std::string& name, double rho, double E, double nu) {
  std::ostringstream s;
  s.precision(17);
  s << "[materials." << name << "]\nmodel = \"grain\"\ndensity = " << rho << "\nE = " << E << "\nnu = " << nu << "\n";
  return s.str();
}

struct Impact {
  double overlap = 0, force = 0, duration = 0, rebound = 0;
};

// Hertz values for effective radius R, modulus E*, mass m* and approach speed v.
Impact hertz(double R, double Es, double m, double v) {
  Impact h;
  h.overlap = std::pow(15 * m * v * v / (16 * Es * std::sqrt(R)), 0.4);
  h.force = 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(h.overlap, 1.5);
  h.duration = 2.87 * std::pow(m * m / (R * Es * Es * v), 0.2);
  return h;
}

// Chung & Ooi test 1: two glass spheres, R = 10 mm, head-on at 10 m/s each.
TEST(DemImpact, ChungOoiTest1TwoSpheres) {
  const double R = 0.01, E = 48e9, nu = 0.2, rho = 2800, v = 10;
  const double mass = rho * 4.0 / 3.0 * pi * R * R * R;
  const Impact h = hertz(R / 2, E / (2 * (1 - nu * nu)), mass / 2, 2 * v);
  EXPECT_NEAR(h.overlap, 274.1e-6, 0.2e-6);  // the closed form gives the published values
  EXPECT_NEAR(h.force, 10.70e3, 0.01e3);
  EXPECT_NEAR(h.duration, 40.4e-6, 0.1e-6);
  const double dt = h.duration / 400;
  const double ca[3] = {-R - 1e-4, 0, 0}, cb[3] = {R + 1e-4, 0, 0}, va[3] = {v, 0, 0}, vb[3] = {-v, 0, 0};
  const std::string text = header(3, 2 * R, dt, "[0.0, 0.0, 0.0]") + material("glass", rho, E, nu) +
                           one_grain("a", "glass", ca, 2 * R, va) + one_grain("b", "glass", cb, 2 * R, vb) +
                           "[contacts.glass]\nrestitution = 1.0\nfriction = 0.0\n";
  System<3> sim(dem_case_from_text("chung_ooi_1", text));
  sim.initialise();
  GrainReader<3> read(sim);
  Impact got;
  double t_in = -1, t_out = -1, prev_overlap = -1e-4;
  for (int step = 0; step < 2000 && t_out < 0; ++step) {
    sim.advance(dt);
    const GrainState a = read(0), b = read(1);
    const double overlap = 2 * R - (b.x[0] - a.x[0]);
    got.overlap = std::max(got.overlap, overlap);
    got.force = std::max(got.force, std::fabs(a.f[0]));
    if (overlap > 0 && prev_overlap <= 0) t_in = sim.time() - dt * overlap / (overlap - prev_overlap);
    if (overlap <= 0 && prev_overlap > 0) t_out = sim.time() - dt * overlap / (overlap - prev_overlap);
    got.rebound = b.v[0];
    prev_overlap = overlap;
  }
  got.duration = t_out - t_in;
  std::printf("two glass spheres: overlap %.2f um (Hertz %.2f), force %.4f kN (%.4f), contact %.3f us (%.3f)\n",
              got.overlap * 1e6, h.overlap * 1e6, got.force * 1e-3, h.force * 1e-3, got.duration * 1e6, h.duration * 1e6);
  EXPECT_NEAR(got.overlap / h.overlap, 1, 0.01) << got.overlap;
  EXPECT_NEAR(got.force / h.force, 1, 0.01) << got.force;
  EXPECT_NEAR(got.duration / h.duration, 1, 0.01) << got.duration;
  EXPECT_NEAR(got.rebound / v, 1, 0.01) << "an elastic impact returns the speed";
}

// The same impact across a periodic boundary: grain a crosses x = 0.05 (and wraps to -0.05)
// during the contact; overlap, force and rebound are those of the interior impact.
TEST(DemImpact, ChungOoiTest1AcrossAPeriodicBoundary) {
  const double R = 0.01, E = 48e9, nu = 0.2, rho = 2800, v = 10;
  const double mass = rho * 4.0 / 3.0 * pi * R * R * R;
  const Impact h = hertz(R / 2, E / (2 * (1 - nu * nu)), mass / 2, 2 * v);
  const double dt = h.duration / 400, L = 0.1;
  const double ca[3] = {0.04995, 0, 0}, cb[3] = {0.04995 + 2 * R + 2e-4 - L, 0, 0};
  const double va[3] = {v, 0, 0}, vb[3] = {-v, 0, 0};
  std::string text = header(3, 2 * R, dt, "[0.0, 0.0, 0.0]") + material("glass", rho, E, nu) +
                     one_grain("a", "glass", ca, 2 * R, va) + one_grain("b", "glass", cb, 2 * R, vb) +
                     "[contacts.glass]\nrestitution = 1.0\nfriction = 0.0\n";
  text.replace(text.find("min = [-1.0, -1.0, -1.0]"), 24, "min = [-0.05, -1.0, -1.0]");
  text.replace(text.find("max = [1.0, 1.0, 1.0]"), 21, "max = [0.05, 1.0, 1.0]\nperiodic = [true, false, false]");
  System<3> sim(dem_case_from_text("periodic_impact", text));
  sim.initialise();
  GrainReader<3> read(sim);
  double overlap_max = 0, force_max = 0;
  bool wrapped = false;
  for (int step = 0; step < 1200; ++step) {
    sim.advance(dt);
    const GrainState a = read(0), b = read(1);
    double d = b.x[0] - a.x[0];
    if (d > 0.5 * L) d -= L;
    if (d < -0.5 * L) d += L;
    overlap_max = std::max(overlap_max, 2 * R - d);
    force_max = std::max(force_max, std::fabs(a.f[0]));
    wrapped = wrapped || a.x[0] < 0;
    ASSERT_TRUE(a.x[0] >= -0.05 && a.x[0] < 0.05) << "positions stay in the periodic box";
  }
  EXPECT_TRUE(wrapped) << "grain a must cross the boundary";
  EXPECT_NEAR(overlap_max / h.overlap, 1, 0.01);
  EXPECT_NEAR(force_max / h.force, 1, 0.01);
  EXPECT_NEAR(read(1).v[0] / v, 1, 0.01) << "b rebounds at the impact speed";
}

// One sphere dropped on a rigid plane z = 0 at speed v, with restitution e (clipped or not).
Impact sphere_on_plane(const std::string& tag, double R, double E, double nu, double rho, double v, double e,
                       bool clip, double vt = 0, double mu = 0, double* spin = nullptr) {
  const double mass = rho * 4.0 / 3.0 * pi * R * R * R;
  const Impact h = hertz(R, E / (1 - nu * nu), mass, v);
  const double dt = h.duration / 400;
  const double c[3] = {0, 0, R + 1e-3 * R}, vel[3] = {vt, 0, -v};
  std::ostringstream k;
  k << "[contacts.all]\nrestitution = " << e << "\nfriction = " << mu << "\nno_attraction = " << (clip ? "true" : "false") << "\n";
  const std::string text = header(3, 2 * R, dt, "[0.0, 0.0, 0.0]") + material("alloy", rho, E, nu) +
                           "[materials.rigid]\nmodel = \"grain\"\nrigid = true\n" +
                           one_grain("ball", "alloy", c, 2 * R, vel) +
                           "[geometry.floor]\ntype = \"plane\"\nmaterial = \"rigid\"\npoint = [0.0, 0.0, 0.0]\n"
                           "normal = [0.0, 0.0, 1.0]\n" + k.str();
  System<3> sim(dem_case_from_text(tag, text));
  sim.initialise();
  GrainReader<3> read(sim);
  Impact got;
  double t_in = -1, t_out = -1, prev = -1e-3 * R;
  for (int step = 0; step < 5000 && t_out < 0; ++step) {
    sim.advance(dt);
    const GrainState a = read(0);
    const double overlap = R - a.x[2];
    got.overlap = std::max(got.overlap, overlap);
    got.force = std::max(got.force, a.f[2]);
    if (overlap > 0 && prev <= 0) t_in = sim.time() - dt * overlap / (overlap - prev);
    if (overlap <= 0 && prev > 0) t_out = sim.time() - dt * overlap / (overlap - prev);
    prev = overlap;
  }
  for (int step = 0; step < 50; ++step) sim.advance(dt);  // clear of the plane
  const GrainState a = read(0);
  got.duration = t_out - t_in;
  got.rebound = a.v[2] / v;
  if (spin) {
    spin[0] = a.v[0];
    spin[1] = a.w[1];
  }
  return got;
}

// Chung & Ooi test 2: an Al-alloy sphere (R = 0.1 m) on a rigid plane at 0.2 m/s.
TEST(DemImpact, ChungOoiTest2SphereOnRigidPlane) {
  const double R = 0.1, E = 70e9, nu = 0.3, rho = 2699, v = 0.2;
  const Impact h = hertz(R, E / (1 - nu * nu), rho * 4.0 / 3.0 * pi * R * R * R, v);
  EXPECT_NEAR(h.overlap, 49.7e-6, 0.1e-6);
  EXPECT_NEAR(h.force, 11.37e3, 0.02e3);
  EXPECT_NEAR(h.duration, 732e-6, 1e-6);
  const Impact got = sphere_on_plane("chung_ooi_2", R, E, nu, rho, v, 1.0, false);
  std::printf("alloy sphere on rigid plane: overlap %.3f um (Hertz %.3f), force %.4f kN (%.4f), contact %.2f us (%.2f)\n",
              got.overlap * 1e6, h.overlap * 1e6, got.force * 1e-3, h.force * 1e-3, got.duration * 1e6, h.duration * 1e6);
  EXPECT_NEAR(got.overlap / h.overlap, 1, 0.01) << got.overlap;
  EXPECT_NEAR(got.force / h.force, 1, 0.01) << got.force;
  EXPECT_NEAR(got.duration / h.duration, 1, 0.01) << got.duration;
}

// The restitution coefficient asked is the one returned (Tsuji's dashpot is exact for Hertz; with
// the pull clipped the damping ratio is remapped), from 0.2 to 1, within 5 % (issue 14).
TEST(DemImpact, RestitutionReturned) {
  for (bool clip : {false, true})
    for (double e : {0.2, 0.5, 0.8, 1.0}) {
      const Impact got = sphere_on_plane("restitution", 0.1, 70e9, 0.3, 2699, 0.2, e, clip);
      std::printf("restitution asked %.2f%s: returned %.4f\n", e, clip ? " (no attraction)" : "", got.rebound);
      EXPECT_NEAR(got.rebound / e, 1, 0.05) << "e = " << e << (clip ? " clipped" : "");
      EXPECT_NEAR(got.rebound / e, 1, 0.01) << "e = " << e << (clip ? " clipped" : "") << " (within 1 % expected)";
    }
  // without the remapping, clipping returns e = 0.32 for 0.2 (the integration behind it)
  EXPECT_NEAR(restitution_of(damping_ratio(0.2, true, false), true, true), 0.325, 0.005);
}

// Chung & Ooi test 4 (oblique impact), in gross sliding: the tangential impulse is mu times the
// normal one, m (1 + e) v_n, so the sphere leaves with v_t - mu (1 + e) v_n and spin
// 5 mu (1 + e) v_n / (2 R) (Maw, Barber & Fawcett 1976's sliding regime).
TEST(DemImpact, ObliqueImpactInGrossSliding) {
  const double R = 0.1, v = 0.2, mu = 0.1;
  for (double vt : {1.0, 2.0}) {
    double out[2];
    sphere_on_plane("oblique", R, 70e9, 0.3, 2699, v, 1.0, false, vt, mu, out);
    std::printf("oblique impact v_t/v_n = %.0f: v_t out %.5f (impulse theory %.5f), spin %.4f (%.4f)\n", vt / v, out[0],
                vt - mu * 2 * v, out[1], 2.5 * mu * 2 * v / R);
    EXPECT_NEAR(out[0] / (vt - mu * 2 * v), 1, 0.005) << "tangential rebound at v_t = " << vt;
    EXPECT_NEAR(out[1] / (2.5 * mu * 2 * v / R), 1, 0.01) << "spin at v_t = " << vt;  // +y: friction -x at the bottom
  }
}

// A contact in rigid rotation: the relative velocity at the contact is zero, so the tangential
// spring only turns with the pair: its magnitude stays, its direction follows the rotation.
void rigid_rotation(int axis_of_preload) {
  const double R = 0.01, E = 1e8, nu = 0.3, rho = 2500, overlap = 2e-5;
  const double ca[3] = {-(R - overlap / 2), 0, 0}, cb[3] = {R - overlap / 2, 0, 0}, z[3] = {0, 0, 0};
  const std::string text = header(3, 2 * R, 1e-6, "[0.0, 0.0, 0.0]") + material("g", rho, E, nu) +
                           one_grain("a", "g", ca, 2 * R, z) + one_grain("b", "g", cb, 2 * R, z) +
                           "[contacts.g]\nrestitution = 1.0\nfriction = 10.0\n";
  System<3> sim(dem_case_from_text("rigid_rotation", text));
  sim.initialise();
  Grains<3>& G = sim.grains();
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.v);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.w);
  const double dt = 1e-6;
  // preload: one step of relative tangential sliding along y (in the rotation plane about z) or z
  v(1, axis_of_preload) = 1.0;
  Kokkos::deep_copy(G.v, v);
  grain_forces(G, sim.grain_params(), dt);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.f);
  const double F0 = std::hypot(f(0, 1), f(0, 2));
  ASSERT_GT(F0, 0);
  // then rotate the pair rigidly about z at Omega: positions, velocities Omega x r, spins Omega
  const double Omega = 500.0;
  const int steps = 4000;  // 0.5 mrad a step, 2 rad in all
  for (int k = 1; k <= steps; ++k) {
    const double th = Omega * k * dt, c = std::cos(th), s = std::sin(th);
    for (int i = 0; i < 2; ++i) {
      const double x0 = i == 0 ? ca[0] : cb[0];
      x(i, 0) = x0 * c;
      x(i, 1) = x0 * s;
      x(i, 2) = 0;
      v(i, 0) = -Omega * x(i, 1);
      v(i, 1) = Omega * x(i, 0);
      v(i, 2) = 0;
      w(i, 0) = 0;
      w(i, 1) = 0;
      w(i, 2) = Omega;
    }
    Kokkos::deep_copy(G.x, x);
    Kokkos::deep_copy(G.v, v);
    Kokkos::deep_copy(G.w, w);
    grain_forces(G, sim.grain_params(), dt);
  }
  Kokkos::deep_copy(f, G.f);
  const double th = Omega * steps * dt;
  // the tangential part of the force on grain a, against the preload's direction turned by th
  const double n[3] = {std::cos(th), std::sin(th), 0};
  double ft[3] = {f(0, 0), f(0, 1), f(0, 2)};
  const double fn = ft[0] * n[0] + ft[1] * n[1];
  for (int a = 0; a < 3; ++a) ft[a] -= fn * n[a];
  const double mag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  // 1e-6 (the issue's); a float build's rounding over the steps allows steps x epsilon
  const double tol = std::max(1e-6, steps * double(std::numeric_limits<Real>::epsilon()));
  EXPECT_NEAR(mag / F0, 1, tol) << "the tangential force's magnitude";
  double expect[3];
  if (axis_of_preload == 1) {  // along y at the start: along the turned tangent (-sin, cos, 0)
    expect[0] = -std::sin(th);
    expect[1] = std::cos(th);
    expect[2] = 0;
  } else {
    expect[0] = 0;
    expect[1] = 0;
    expect[2] = 1;
  }
  double cosang = 0;
  for (int a = 0; a < 3; ++a) cosang += ft[a] * expect[a] / mag;
  const double angle = std::acos(std::min(1.0, std::fabs(cosang)));
  EXPECT_LT(angle, tol) << "the force turned with the pair (angle off " << angle << " rad)";
  EXPECT_GT(th, 1.0) << "the pair must turn a good angle";
}

TEST(DemHistory, RigidRotationInTheTangentPlane) { rigid_rotation(1); }
TEST(DemHistory, RigidRotationAlongTheAxis) { rigid_rotation(2); }

// Newton's third law: over a packing of touching, sliding and spinning grains (no walls, no
// gravity), contact forces sum to zero and so do their moments about the origin, to rounding.
TEST(DemConservation, ForcesAndMomentsSumToZero) {
  const std::string text =
      std::string("dimension = 3\ndp = 0.00995\ngravity = [0.0, 0.0, 0.0]\n[time]\nend = 1.0\n") +
      "[domain]\nmin = [-0.1, -0.1, -0.1]\nmax = [0.2, 0.2, 0.2]\n" + material("g", 2500, 1e7, 0.3) +
      "[geometry.pack]\nkind = \"grains\"\ntype = \"box\"\nmaterial = \"g\"\ndiameter = 0.01\n"
      "min = [0.0, 0.0, 0.0]\nmax = [0.0597, 0.0597, 0.0597]\n"
      "[contacts.g]\nrestitution = 0.5\nfriction = 0.3\nrolling = \"epsd\"\nrolling_friction = 0.1\n";
  System<3> sim(dem_case_from_text("newton", text));
  Grains<3>& G = sim.grains();
  // random velocities and spins, so the contacts slide and roll
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.v);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.w);
  unsigned s = 12345;
  auto rnd = [&]() { s = s * 1103515245u + 12345u; return double((s >> 8) & 0xffff) / 65535.0 - 0.5; };
  for (int i = 0; i < G.n; ++i)
    for (int a = 0; a < 3; ++a) {
      v(i, a) = Real(0.005 * rnd());
      w(i, a) = Real(2 * rnd());
    }
  Kokkos::deep_copy(G.v, v);
  Kokkos::deep_copy(G.w, w);
  sim.initialise();
  for (int k = 0; k < 20; ++k) sim.advance(sim.next_dt());
  const GrainTotals t = grain_totals(G, sim.grain_params());
  ASSERT_GT(t.contacts, 200) << "the packing must stay in contact";
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.x);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.f);
  auto tq = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.tq);
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0}, scale = 0, mscale = 0;
  for (int i = 0; i < G.n; ++i) {
    const double fi[3] = {f(i, 0), f(i, 1), f(i, 2)}, xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
    const double m[3] = {xi[1] * fi[2] - xi[2] * fi[1] + tq(i, 0), xi[2] * fi[0] - xi[0] * fi[2] + tq(i, 1),
                         xi[0] * fi[1] - xi[1] * fi[0] + tq(i, 2)};
    for (int a = 0; a < 3; ++a) {
      F[a] += fi[a];
      M[a] += m[a];
      scale += std::fabs(fi[a]);
      mscale += std::fabs(m[a]);
    }
  }
  const double tol = 1e3 * double(std::numeric_limits<Real>::epsilon());
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::fabs(F[a]), tol * scale) << "sum of forces, axis " << a;
    EXPECT_LT(std::fabs(M[a]), tol * mscale) << "sum of moments, axis " << a;
  }
}


// A table whose pair is one-sided (grain b's row lost grain a) must be reported, not linked to
// another pair's force slot: link_partner_slots names the grain that still lists the other.
TEST(DemTable, OneSidedPairIsReported) {
  const std::string text =
      std::string("dimension = 3\ndp = 0.00995\ngravity = [0.0, 0.0, 0.0]\n[time]\nend = 1.0\n") +
      "[domain]\nmin = [-0.1, -0.1, -0.1]\nmax = [0.2, 0.2, 0.2]\n" + material("g", 2500, 1e7, 0.3) +
      "[geometry.pack]\nkind = \"grains\"\ntype = \"box\"\nmaterial = \"g\"\ndiameter = 0.01\n"
      "min = [0.0, 0.0, 0.0]\nmax = [0.0397, 0.0397, 0.0397]\n"
      "[contacts.g]\nrestitution = 0.5\nfriction = 0.3\n";
  System<3> sim(dem_case_from_text("one_sided", text));
  sim.initialise();
  Grains<3>& G = sim.grains();
  ASSERT_EQ(link_partner_slots(G), -1) << "a fresh table is symmetric";
  // drop the last partner of the grain with the most partners, wherever it sits in the row
  auto nn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.nn);
  auto nbr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.nbr);
  int b = 0;
  for (int i = 1; i < G.n; ++i)
    if (nn(i) > nn(b)) b = i;
  ASSERT_GT(nn(b), 1);
  const int a = nbr(b, nn(b) - 1);  // a still lists b
  nn(b) -= 1;
  Kokkos::deep_copy(G.nn, nn);
  const int first = link_partner_slots(G);
  EXPECT_EQ(first, a) << "the one-sided pair (" << a << ", " << b << ") is not named by " << a;
}

}  // namespace
}  // namespace geosph
