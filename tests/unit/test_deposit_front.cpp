// The `front` probe at a thickness in metres (diagnostics/probes.hpp, deposit_front) on a soil
// step whose averaged thickness is known in closed form: a slab T1 = 20 mm thick on x in
// [0, 0.2] m, then T2 = 5 mm on [0.2, 0.3] m, dp = 2.5 mm, window w = 11 mm. The probe averages
// with triangular weights that vanish at +-w (diagnostics/thickness_front.hpp), so across an edge
// at x_e where the thickness drops by dT the average is the drop times 1 - F(x - x_e), F the
// triangle's distribution function: F(z) = (1 + z/w)^2 / 2 on [-w, 0], 1 - (1 - z/w)^2 / 2 on
// [0, w]. Its crossing of t:
//   step (T2 < t < T1):  1 - F(x - 0.2) = (t - T2) / (T1 - T2)
//   end  (t < T2):       1 - F(x - 0.3) = t / T2, where that lies within the soil; beyond its last
//                        particle (x = 0.3 - dp / 2) the front is that particle
// and -inf where the soil is nowhere that thick. The probe sees particles dp apart on nodes w / 8
// apart, not the continuum: within dp / 10 of the crossing (a probe that counted whole particles
// would be off by up to dp; a lost factor in the weights or the node spacing moves it by more than
// dp). 2D per unit depth; in 3D the same step extruded over 10 mm across the flow (the probe
// divides by the soil's width across it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "sim/system.hpp"

namespace geosph {
namespace {

const double T1 = 0.02, T2 = 0.005, w = 0.011, dp = 0.0025;
const double thicknesses[4] = {0.012, 0.004, 0.03, 0.001};

Case step_case(int D) {
  std::filesystem::create_directories(GEOSPH_TEST_OUTPUT);
  const std::string path = std::string(GEOSPH_TEST_OUTPUT) + "/deposit_front_" + std::to_string(D) + "d.toml";
  std::ofstream f(path);
  auto box = [&](const char* name, double x0, double x1, double top) {
    f << "[geometry." << name << "]\ntype = \"box\"\nkind = \"soil\"\nmaterial = \"soil\"\n";
    if (D == 2) f << "min = [" << x0 << ", 0.0]\nmax = [" << x1 << ", " << top << "]\n";
    else f << "min = [" << x0 << ", 0.0, 0.0]\nmax = [" << x1 << ", 0.01, " << top << "]\n";
  };
  f << "dimension = " << D << "\ndp = " << dp << "\ngravity = " << (D == 2 ? "[0.0, 0.0]" : "[0.0, 0.0, 0.0]")
    << "\n";
  box("thick", 0.0, 0.2, T1);
  box("thin", 0.2, 0.3, T2);
  f << "[materials.soil]\nmodel = \"drucker_prager\"\ndensity = 2000.0\nE = 1.0e6\nnu = 0.3\nphi = 30.0\n"
    << "[initial_stress]\nmethod = \"none\"\n[time]\nend = 1.0\n[domain]\n"
    << (D == 2 ? "min = [-0.05, -0.05]\nmax = [0.4, 0.1]\n" : "min = [-0.05, -0.05, -0.05]\nmax = [0.4, 0.06, 0.1]\n");
  for (int k = 0; k < 4; ++k)
    f << "[probes.front" << k << "]\ntype = \"front\"\nkind = \"soil\"\naxis = 0\nmin_thickness = " << thicknesses[k]
      << "\nwindow = " << w << "\n";
  f.close();
  return load_case(path, {});
}

template <int D>
void check_step() {
  const Case c = step_case(D);
  System<D> sim(c);
  sim.initialise();
  const std::vector<double> v = sim.probe_values();
  ASSERT_EQ(v.size(), 4u);
  // where 1 - F(x - edge) = p
  auto crossing = [](double edge, double p) {
    return edge + (1 - p <= 0.5 ? w * (std::sqrt(2 * (1 - p)) - 1) : w * (1 - std::sqrt(2 * p)));
  };
  const double step = crossing(0.2, (thicknesses[0] - T2) / (T1 - T2)), end = crossing(0.3, thicknesses[1] / T2);
  const double last = 0.3 - 0.5 * dp, beyond = crossing(0.3, thicknesses[3] / T2);
  std::printf("%dD deposit front: t = 12 mm at %.5f m (crossing %.5f), t = 4 mm at %.5f m (crossing %.5f), "
              "t = 1 mm at %.5f m (crossing %.5f, last particle %.5f)\n", D, v[0], step, v[1], end, v[3], beyond, last);
  EXPECT_LT(std::fabs(v[0] - step), 0.1 * dp);
  EXPECT_LT(std::fabs(v[1] - end), 0.1 * dp);
  EXPECT_TRUE(std::isinf(v[2]) && v[2] < 0) << "no soil is 30 mm thick";
  ASSERT_GT(beyond, last + dp);
  // (the particle's own coordinate: in single precision 0.29875 is stored 1.3e-8 off)
  EXPECT_NEAR(v[3], last, 1e-9 + 4 * real_epsilon * last) << "the front lies beyond the soil";
}

TEST(DepositFront, StepIn2D) { check_step<2>(); }
TEST(DepositFront, StepIn3D) { check_step<3>(); }

}  // namespace
}  // namespace geosph
