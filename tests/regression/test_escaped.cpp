// Particles leaving the domain ([domain] escaped): with gravity pointing up, a soil block and a
// water block fall freely out of the domain's top. Each row leaves when y0 + g t^2 / 2 passes the
// top; a removed particle is recorded there at the free-fall speed g t; mass is conserved by what
// stays plus what was removed; the other phase's range survives the soil's removal; a restart from
// a snapshot taken after removals is bit-identical; the cap and escaped = "stop" end the run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "case/case.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"
#include "sim/system.hpp"
#include "support/snapshot_compare.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

constexpr double g = 9.81, dp = 0.01, top = 0.12;

// Soil rows at y0 = 0.005 ... 0.095 (x in [0, 0.1]), water rows at 0.005 ... 0.045 (x in [0.2, 0.3]),
// apart by more than the kernel support so the blocks never touch: the coupling fields ride along
// but no force passes.
std::string write_case() {
  const std::string dir = std::string(GEOSPH_TEST_OUTPUT) + "/escaped";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/free_fall_up.toml";
  std::ofstream f(path);
  f << R"(dimension = 2
dp = 0.01
gravity = [0.0, 9.81]
[geometry.soil]
type = "box"
kind = "soil"
material = "sand"
min = [0.0, 0.0]
max = [0.1, 0.1]
[geometry.water]
type = "box"
kind = "fluid"
material = "water"
min = [0.2, 0.0]
max = [0.3, 0.05]
[materials.sand]
model = "drucker_prager"
grain_density = 2500.0
porosity = 0.4
grain_diameter = 1.0e-3
E = 1.0e6
nu = 0.3
phi = 30.0
c = 0.0
[materials.water]
model = "tait"
density = 1000.0
c0 = 20.0
[initial_stress]
method = "none"
[time]
end = 0.15
output_every = 0.05
[domain]
min = [-0.1, -0.1]
max = [0.4, 0.12]
escaped = "remove"
max_escaped_fraction = 1.0
)";
  return path;
}

// Rows of n_per_row particles at y0 = dp/2 + k dp, k < rows, still inside at time t.
int expected_inside(int rows, int n_per_row, double t) {
  int inside = 0;
  for (int k = 0; k < rows; ++k)
    if (dp / 2 + k * dp + 0.5 * g * t * t <= top) inside += n_per_row;
  return inside;
}

double total_mass(Particles<2>& P) {
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.m);
  double s = 0;
  for (int i = P.soil_begin(); i < P.fluid_end(); ++i) s += m(i);
  return s;
}

TEST(Escaped, FreeFallRowsLeaveOnTimeAndMassIsKept) {
  const Case c = load_case(write_case(), {});
  System<2> sim(c);
  sim.initialise();
  ASSERT_EQ(sim.soil(), 100);
  ASSERT_EQ(sim.fluid(), 50);
  const double m_soil = Real(1500.0 * dp * dp), m_water = Real(1000.0 * dp * dp);  // as stored
  const double mass0 = total_mass(sim.particle_views());
  int removed_soil = 0, removed_water = 0;
  bool checked_mid = false;
  while (sim.time() < c.t_end - 1e-12) {
    sim.advance(sim.next_dt());
    for (const EscapedParticle& e : sim.take_escaped()) {
      EXPECT_GT(e.x[1], top);
      // it crossed the top within the last step: y0 + g t^2 / 2 - top < v dt
      const double v_free = g * e.time;
      EXPECT_NEAR(e.v[1], v_free, 0.01 * v_free) << "not in free fall when removed";
      EXPECT_NEAR(e.v[0], 0.0, 5e-3 * v_free);  // the blocks' corners spread a little (free surface)
      if (e.kind == Kind::Soil) {
        ++removed_soil;
        EXPECT_LT(e.x[0], 0.1);
      } else {
        ++removed_water;
        EXPECT_GT(e.x[0], 0.2);
      }
    }
    // t = 0.1 s: three soil rows (y0 > 0.071) gone, the water untouched
    if (!checked_mid && sim.time() >= 0.1) {
      checked_mid = true;
      EXPECT_EQ(sim.soil(), expected_inside(10, 10, sim.time()));
      EXPECT_EQ(sim.soil(), 70);
      EXPECT_EQ(sim.fluid(), 50);
    }
  }
  // t = 0.15 s: rows with y0 > top - g t^2 / 2 = 0.0096 gone: one soil row and one water row stay
  EXPECT_EQ(sim.soil(), expected_inside(10, 10, sim.time()));
  EXPECT_EQ(sim.fluid(), expected_inside(5, 10, sim.time()));
  EXPECT_EQ(sim.soil(), 10);
  EXPECT_EQ(sim.fluid(), 10);
  EXPECT_EQ(sim.escaped_soil(), removed_soil);
  EXPECT_EQ(sim.escaped_fluid(), removed_water);
  EXPECT_EQ(removed_soil + sim.soil(), 100);
  EXPECT_EQ(removed_water + sim.fluid(), 50);
  const double mass1 = total_mass(sim.particle_views()) + removed_soil * m_soil + removed_water * m_water;
  EXPECT_NEAR(mass1, mass0, 1e-12 * mass0);
  // what stays is still in free fall and still in its kind's range
  auto& P = sim.particle_views();
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto kind = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.kind);
  for (int i = P.soil_begin(); i < P.fluid_end(); ++i) {
    EXPECT_EQ(kind(i), i < P.soil_end() ? int(Kind::Soil) : int(Kind::Fluid)) << "particle " << i;
    EXPECT_NEAR(v(i, 1), g * sim.time(), 0.01 * g * sim.time()) << "particle " << i;
    EXPECT_LE(x(i, 1), top);
  }
}

TEST(Escaped, RestartAfterRemovalsIsBitIdentical) {
  const Case c = load_case(write_case(), {});
  RunOptions full;
  full.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/escaped/full";
  full.quiet = true;
  const RunResult a = run_case(c, full);
  RunOptions cont = full;
  cont.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/escaped/continued";
  cont.restart = full.out_dir + "/particles_000002.h5";  // t = 0.1 s: 30 soil particles removed
  const RunResult b = run_case(c, cont);
  const SnapshotData mid = read_snapshot(cont.restart);
  const SnapshotData sa = read_snapshot(a.last_snapshot), sb = read_snapshot(b.last_snapshot);
  EXPECT_EQ(mid.escaped_soil, 30);
  EXPECT_EQ(mid.escaped_fluid, 0);
  EXPECT_EQ(sa.escaped_soil, 90);
  EXPECT_EQ(sa.escaped_fluid, 40);
  EXPECT_EQ(snapshot_difference(sa, sb), "") << "the continued run differs from the uninterrupted one";
}

TEST(Escaped, CapAndStopEndTheRunNamingTheParticle) {
  const std::string path = write_case();
  {
    const Case c = load_case(path, {"domain.max_escaped_fraction=0.05"});  // 7.5 of 150
    System<2> sim(c);
    sim.initialise();
    try {
      while (sim.time() < c.t_end) sim.advance(sim.next_dt());
      FAIL() << "the run went past the cap";
    } catch (const RunError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("max_escaped_fraction"), std::string::npos) << msg;
      EXPECT_NE(msg.find("soil"), std::string::npos) << msg;
      EXPECT_EQ(sim.escaped_soil(), 10) << "the first row (10 particles) passes the cap of 7.5";
    }
  }
  {
    const Case c = load_case(path, {"domain.escaped=\"stop\""});
    System<2> sim(c);
    sim.initialise();
    try {
      while (sim.time() < c.t_end) sim.advance(sim.next_dt());
      FAIL() << "escaped = stop did not stop";
    } catch (const RunError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("soil particle"), std::string::npos) << msg;
      EXPECT_NE(msg.find("left the domain"), std::string::npos) << msg;
      EXPECT_EQ(sim.escaped_soil(), 0);
    }
  }
}

}  // namespace
}  // namespace geosph
