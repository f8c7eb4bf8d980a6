// Servo walls and the Love-Weber stress (issue 14 test 6): a random disk packing compressed
// isotropically by servo walls, without gravity, to 100 kPa. In equilibrium the walls hold their
// target and the Love-Weber stress of the packing (sum of branch x contact force over the box
// volume, compression negative) equals the wall stress: in static equilibrium the mean stress of
// a body is its boundary tractions' (Love 1927), so the gap is the unbalanced force's order
// (1e-6 here); gated at 1e-4, as is the servo's hold on its target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "case/case.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

double probe(const RunResult& r, const std::string& name, std::size_t row) {
  for (std::size_t k = 0; k < r.probe_names.size(); ++k)
    if (r.probe_names[k] == name) return r.probes[row][k + 1];
  ADD_FAILURE() << "no probe " << name;
  return 0;
}

TEST(DemServo, LoveWeberStressEqualsWallStress) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dem/servo_compression_2d.toml", {});
  RunOptions o;
  o.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/dem_servo";
  o.quiet = true;
  const RunResult r = run_case(c, o);
  const std::size_t last = r.probes.size() - 1;
  const double sxx = probe(r, "sxx_wall", last), syy = probe(r, "syy_wall", last);
  const double lxx = probe(r, "sxx_lw", last), lyy = probe(r, "syy_lw", last);
  std::printf("walls %.1f / %.1f Pa, Love-Weber %.1f / %.1f Pa, unbalanced force ratio %.2e, porosity %.4f\n", sxx,
              syy, lxx, lyy, probe(r, "unbalanced", last), probe(r, "porosity", last));
  EXPECT_LT(probe(r, "unbalanced", last), 1e-3) << "the packing must be in equilibrium";
  EXPECT_NEAR(sxx / 1e5, 1, 1e-4) << "the x walls hold their target";
  EXPECT_NEAR(syy / 1e5, 1, 1e-4) << "the y walls hold their target";
  EXPECT_NEAR(-lxx / sxx, 1, 1e-4) << "Love-Weber xx against the wall stress";
  EXPECT_NEAR(-lyy / syy, 1, 1e-4) << "Love-Weber yy against the wall stress";
  EXPECT_LT(probe(r, "porosity", last), probe(r, "porosity", 0) - 0.2) << "the servo must have compacted the packing";
}

}  // namespace
}  // namespace geosph
