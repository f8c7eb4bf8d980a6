// The `gauge` probe (diagnostics/probes.hpp, gauge_surface): the free surface's height where the
// water's kernel fill falls through 1/2, minus the still level. On a water body whose top is the
// line z = 0.16 - 0.2 x (a polygon filled on the dp lattice, dp = 2.5 mm), a gauge reads that line
// within 0.05 dp at three positions (0.01 dp measured); on a flat surface (the top particles' row
// + dp/2) within 0.05 dp (0.005 dp); beyond the water -inf. (The `surface` probe, the highest
// particle + dp/2, moves in steps of dp on the sloped line.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "sim/system.hpp"

namespace geosph {
namespace {

const double dp = 0.0025, still = 0.1;
const double gauges[4] = {0.075, 0.15, 0.225, 0.5};  // the last beyond the water

Case water_case(bool sloped) {
  std::filesystem::create_directories(GEOSPH_TEST_OUTPUT);
  const std::string path = std::string(GEOSPH_TEST_OUTPUT) + (sloped ? "/gauge_sloped.toml" : "/gauge_flat.toml");
  std::ofstream f(path);
  f << "dimension = 2\ndp = " << dp << "\ngravity = [0.0, 0.0]\n[geometry.water]\ntype = \"polygon\"\n"
    << "kind = \"fluid\"\nmaterial = \"water\"\nhydrostatic = false\n"
    << (sloped ? "points = [[0.0, 0.0], [0.3, 0.0], [0.3, 0.1], [0.0, 0.16]]\n"
               : "points = [[0.0, 0.0], [0.3, 0.0], [0.3, 0.12], [0.0, 0.12]]\n")
    << "[materials.water]\nmodel = \"tait\"\nc0 = 20.0\n[time]\nend = 1.0\n[domain]\nmin = [-0.05, -0.05]\n"
    << "max = [0.6, 0.3]\n";
  for (int k = 0; k < 4; ++k)
    f << "[probes.g" << k << "]\ntype = \"gauge\"\nx = " << gauges[k] << "\nstill_level = " << still << "\n";
  f.close();
  return load_case(path, {});
}

TEST(Gauge, FollowsASlopedAndAFlatSurface) {
  {
    System<2> sim(water_case(true));
    sim.initialise();
    const std::vector<double> v = sim.probe_values();
    ASSERT_EQ(v.size(), 4u);
    for (int k = 0; k < 3; ++k) {
      const double exact = 0.16 - 0.2 * gauges[k] - still;
      std::printf("gauge at x = %.3f on the sloped surface: eta %.5f m, the line %.5f m (%+.2f dp)\n", gauges[k], v[k],
                  exact, (v[k] - exact) / dp);
      EXPECT_NEAR(v[k], exact, 0.05 * dp);
    }
    EXPECT_TRUE(std::isinf(v[3]) && v[3] < 0) << "no water at x = 0.5";
  }
  System<2> sim(water_case(false));
  sim.initialise();
  const std::vector<double> v = sim.probe_values();
  for (int k = 0; k < 3; ++k) {
    std::printf("gauge at x = %.3f on the flat surface: eta %.5f m against %.5f m (%+.3f dp)\n", gauges[k], v[k],
                0.12 - still, (v[k] - (0.12 - still)) / dp);
    EXPECT_NEAR(v[k], 0.12 - still, 0.05 * dp);
  }
}

}  // namespace
}  // namespace geosph
