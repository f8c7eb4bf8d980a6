// Restart: continuing from a mid-run snapshot reproduces the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include "case/case.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

TEST(Restart, ContinuationIsBitIdentical) {
  // Dam break at a/dp = 20 to T = 1.5, snapshots every T = 0.5: the restart starts at T = 1,
  // mid-collapse, with reordering (every 20 steps) and density diffusion active.
  const std::vector<std::string> sets{"dp=a/20", "time.end=1.5*sqrt(a/(2*9.81))",
                                      "time.output_every=0.5*sqrt(a/(2*9.81))"};
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_2d.toml", sets);
  RunOptions full;
  full.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/restart_full";
  full.quiet = true;
  const RunResult a = run_case(c, full);

  RunOptions cont = full;
  cont.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/restart_continued";
  cont.restart = full.out_dir + "/particles_000002.h5";
  const RunResult b = run_case(c, cont);

  const SnapshotData sa = read_snapshot(a.last_snapshot), sb = read_snapshot(b.last_snapshot);
  ASSERT_GT(sa.step, 100);
  EXPECT_EQ(sa.step, sb.step);
  EXPECT_EQ(sa.time, sb.time);
  ASSERT_EQ(sa.size(), sb.size());
  EXPECT_TRUE(sa.x == sb.x) << "positions differ";
  EXPECT_TRUE(sa.v == sb.v) << "velocities differ";
  EXPECT_TRUE(sa.rho == sb.rho) << "densities differ";
  EXPECT_TRUE(sa.p == sb.p) << "pressures differ";
  EXPECT_TRUE(sa.a == sb.a) << "accelerations differ";
  EXPECT_TRUE(sa.kind == sb.kind);
  // and the two runs really moved the fluid between the snapshots
  const SnapshotData mid = read_snapshot(cont.restart);
  EXPECT_FALSE(mid.x == sa.x);
}

}  // namespace
}  // namespace geosph
