// Elastic P-wave in a laterally confined soil bar: a standing wave v_x = A sin(2 pi x / L) in a
// box periodic on both axes (80 particles per wavelength) (uniaxial strain, plane strain) oscillates with period L / c_p,
// c_p = sqrt((K + 4G/3) / rho). The period comes from the zero crossings of the wave's modal
// amplitude; the speed must be within 3 % of c_p. Artificial stress is off: it is a fix for the
// tensile instability that stiffens nothing and softens tension, which half of a wave is.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "case/case.hpp"
#include "sim/system.hpp"

namespace geosph {
namespace {

TEST(SoilWave, ConfinedBarPWaveSpeed) {
  const double L = 0.8, E = 1e6, nu = 0.3, rho = 1800;
  std::filesystem::create_directories(GEOSPH_TEST_OUTPUT);  // a clean build has no output folder yet
  const std::string path = std::string(GEOSPH_TEST_OUTPUT) + "/soil_wave.toml";
  {
    std::ofstream f(path);
    f << "dimension = 2\ndp = 0.01\ngravity = [0.0, 0.0]\n"
      << "[geometry.bar]\ntype = \"box\"\nkind = \"soil\"\nmaterial = \"soil\"\n"
      << "min = [0.0, 0.0]\nmax = [0.8, 0.08]\n"
      << "[materials.soil]\nmodel = \"drucker_prager\"\ndensity = 1800.0\nE = 1.0e6\nnu = 0.3\n"
      << "phi = 30.0\nc = 1.0e6\nalpha = 0.0\nartificial_stress = 0.0\n"
      << "[initial_stress]\nmethod = \"none\"\n"
      << "[sph]\nkernel = \"wendland\"\nh_over_dp = 1.5\n"
      << "[time]\nend = 1.0\n[domain]\nmin = [0.0, 0.0]\nmax = [0.8, 0.08]\nperiodic = [true, true]\n";
  }
  System<2> sim(load_case(path, {}));
  auto& P = sim.particle_views();
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu)), cp = std::sqrt((K + 4 * G / 3) / rho);
  const double k = 2 * M_PI / L, amp = 1e-4 * cp;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view(P.v);
  for (int i = 0; i < P.n; ++i) {
    v(i, 0) = Real(amp * std::sin(k * x(i, 0)));
    v(i, 1) = 0;
  }
  Kokkos::deep_copy(P.v, v);
  sim.initialise();
  auto modal = [&]() {
    auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.X);
    auto hv = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
    double s = 0;
    for (int i = 0; i < P.n; ++i) s += hv(i, 0) * std::sin(k * hx(i, 0));
    return s;
  };
  std::vector<double> crossings;
  double t_prev = 0, a_prev = modal();
  while (crossings.size() < 3 && sim.time() < 3 * L / cp) {
    sim.advance(sim.next_dt());
    const double a = modal();
    if ((a < 0) != (a_prev < 0))
      crossings.push_back(t_prev + (sim.time() - t_prev) * a_prev / (a_prev - a));
    t_prev = sim.time();
    a_prev = a;
  }
  ASSERT_GE(crossings.size(), 3u) << "the wave did not oscillate";
  const double period = crossings[2] - crossings[0];  // two half-periods
  const double c = L / period;
  std::printf("P-wave: c = %.4f m/s from the period, sqrt((K + 4G/3)/rho) = %.4f m/s (%+.2f %%)\n", c, cp,
              100 * (c / cp - 1));
  EXPECT_NEAR(c / cp, 1.0, 0.03);
}

}  // namespace
}  // namespace geosph
