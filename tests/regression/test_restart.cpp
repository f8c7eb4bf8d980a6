// Restart: continuing from a mid-run snapshot reproduces the uninterrupted run bit for bit, for
// grains (a settling column), for water (the dam break, 2D and 3D), for soil (the column collapse: stress, plastic strain, the friction
// walls' load state, the reference positions) and for moving walls (the accelerated tank). The restart from the snapshot Ctrl-C writes is
// tested in tests/cli/interrupt.sh.
#include <gtest/gtest.h>

#include "case/case.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"
#include "support/snapshot_compare.hpp"

namespace geosph {
namespace {

// Runs `file` with `sets` to its end, then again from its snapshot `from`, and compares the ends.
void expect_restart_bit_identical(const std::string& file, const std::vector<std::string>& sets,
                                  const std::string& tag, int from) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/" + file, sets);
  RunOptions full;
  full.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/restart_" + tag + "_full";
  full.quiet = true;
  const RunResult a = run_case(c, full);

  RunOptions cont = full;
  cont.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/restart_" + tag + "_continued";
  char name[32];
  std::snprintf(name, sizeof name, "/particles_%06d.h5", from);
  cont.restart = full.out_dir + name;
  const RunResult b = run_case(c, cont);

  const SnapshotData sa = read_snapshot(a.last_snapshot), sb = read_snapshot(b.last_snapshot);
  const SnapshotData mid = read_snapshot(cont.restart);
  ASSERT_GT(sa.step - mid.step, 100) << "the continuation must run many steps";
  EXPECT_EQ(snapshot_difference(sa, sb), "") << "the continued run differs from the uninterrupted one";
  EXPECT_FALSE(mid.x() == sa.x()) << "nothing moved between the restart snapshot and the end";
  if (mid.has_soil()) {
    EXPECT_FALSE(mid.stress() == sa.stress());
    EXPECT_FALSE(mid.real("plastic_strain") == sa.real("plastic_strain")) << "the soil must be yielding across the restart";
  }
}

TEST(Restart, WaterContinuationIsBitIdentical) {
  // Dam break at a/dp = 20 to T = 1.5, snapshots every T = 0.5: the restart starts at T = 1,
  // mid-collapse, with reordering (every 20 steps) and density diffusion active.
  expect_restart_bit_identical("dam_break_2d.toml",
                               {"dp=a/20", "time.end=1.5*sqrt(a/(2*9.81))", "time.output_every=0.5*sqrt(a/(2*9.81))"},
                               "water", 2);
}

TEST(Restart, Water3DContinuationIsBitIdentical) {
  // The 3D dam break (periodic slab) at a/dp = 14, as above: in 3D the fluid sums its Verlet rows
  // as SIMD loops, whose lane order must not depend on the row stride the run had grown to.
  expect_restart_bit_identical("dam_break_3d.toml",
                               {"dp=a/14", "time.end=1.5*sqrt(a/(2*9.81))", "time.output_every=0.5*sqrt(a/(2*9.81))"},
                               "water_3d", 2);
}

TEST(Restart, SoilContinuationIsBitIdentical) {
  // Column collapse at L/dp = 20 to 0.3 s, snapshots every 0.1 s: the restart starts at 0.2 s,
  // while the front slides on the friction floor and the soil yields.
  expect_restart_bit_identical("column_collapse_2d.toml", {"dp=width/20", "time.end=0.3", "time.output_every=0.1"},
                               "soil", 2);
}

TEST(Restart, MovingWallContinuationIsBitIdentical) {
  // The accelerated tank at H/15 to 0.6 s: the restart starts at 0.4 s, mid-ramp, walls moving.
  expect_restart_bit_identical("accelerated_tank_2d.toml", {"dp=H/15", "time.end=0.6", "time.output_every=0.2"},
                               "moving_walls", 2);
}

TEST(Restart, CoupledContinuationIsBitIdentical) {
  // The submerged column at H/20 to 0.06 s, cohesionless (c = 0: the top yields), mid gravity ramp
  // (water and soil still moving against each other, drag and buoyancy at work): the restart starts
  // at 0.04 s with the porosity read back.
  expect_restart_bit_identical("submerged_column_2d.toml",
                               {"dp=soil_height/20", "materials.sand.c=0", "time.end=0.06", "time.output_every=0.02"},
                               "coupled", 2);
}

TEST(Restart, MultiRateContinuationIsBitIdentical) {
  // The same column with a 20 MPa skeleton, stepped multi-rate: its P-wave (134 m/s) against the
  // pore water's 50 m/s gives 3 soil sub-steps per water step, all reproduced from the snapshot.
  expect_restart_bit_identical("submerged_column_2d.toml",
                               {"dp=soil_height/20", "materials.sand.c=0", "materials.sand.E=20e6",
                                "coupling.multi_rate=true", "time.end=0.06", "time.output_every=0.02"},
                               "multi_rate", 2);
}

TEST(Restart, CorrectedContinuityContinuationIsBitIdentical) {
  // The same column with the pore water's corrected continuity (its moment matrix and the walls'
  // extrapolated velocity rebuilt from the snapshot's state).
  expect_restart_bit_identical("submerged_column_2d.toml",
                               {"dp=soil_height/20", "materials.sand.c=0", "coupling.continuity=\"corrected\"",
                                "time.end=0.06", "time.output_every=0.02"},
                               "corrected_continuity", 2);
}

// Grains: a settling column (contact history, neighbour table rebuilt across the restart).
TEST(Restart, GrainsSettleBitIdentical) {
  expect_restart_bit_identical("dem/dem_settle_3d.toml",
                               {"geometry.lattice.max=[0.0999, 0.0999, 0.1998]", "time.end=0.012",
                                "time.output_every=0.004", "time.probe_every=0.001"},
                               "dem", 1);
}

}  // namespace
}  // namespace geosph
