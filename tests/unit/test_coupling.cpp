// Soil-water coupling kernels (coupling/): the drag laws' limits, and momentum bookkeeping of the
// interaction passes on a saturated column (issue 13 test 6): the forces the carriers receive and
// the forces spread to the water sum to zero to rounding, with explicit and with implicit drag;
// and the walls' soil state in the multi-rate soil sub-steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "case/case.hpp"
#include "coupling/drag_laws.hpp"
#include "sim/system.hpp"
#include "sph/fluid_rates.hpp"

namespace geosph {
namespace {

// rounding of the build's precision (double: 2.2e-13, float: 1.2e-4)
const double tol = 1e3 * double(std::numeric_limits<Real>::epsilon());

TEST(DragLaws, ViscousLimitsAgree) {
  const DragInputs q{Real(0.4), Real(0), Real(1e-3), Real(1000), Real(1.5e-3), Real(0)};
  const double kc = drag_coefficient(DragModel::KozenyCarman, q);
  // Ergun's viscous term is Kozeny-Carman's with 150
  EXPECT_DOUBLE_EQ(double(drag_ergun(q)), kc);
  DragInputs qd = q;
  qd.k = Real(0.4 * 0.4 * 0.4 * 1.5e-3 * 1.5e-3 / (150 * 0.36));  // Carman's k with 150
  EXPECT_NEAR(double(drag_coefficient(DragModel::Darcy, qd)) / kc, 1, tol);
  // the Ergun / Wen-Yu blend at n = 0.4 is Ergun within 0.1 %
  EXPECT_NEAR(double(drag_coefficient(DragModel::Ergun, q)) / kc, 1, 1e-3);
  // Di Felice at Re -> 0: C_d -> (4.8)^2 / Re, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2) -> 3.7
  const double df = drag_coefficient(DragModel::DiFelice, q);
  const double expect = 0.75 * 4.8 * 4.8 * 1e-3 / (1000 * 0.4 * 1.5e-3) * 1000 * 0.6 * 0.16 * std::pow(0.4, -3.7) / 1.5e-3;
  EXPECT_NEAR(df / expect, 1, tol);
}

TEST(DragLaws, InertialGrowth) {
  // Ergun's inertial term: beta grows linearly with the slip by 1.75 (1 - n) rho / d
  DragInputs q{Real(0.4), Real(1), Real(1e-3), Real(1000), Real(1.5e-3), Real(0)};
  const double b1 = drag_ergun(q);
  q.w = Real(2);
  EXPECT_NEAR(double(drag_ergun(q)) - b1, 1.75 * 0.6 * 1000 / 1.5e-3, tol * b1);
  // Wen-Yu above Re = 1000 has C_d = 0.44: beta proportional to w
  q.n = Real(0.9);
  q.w = Real(10);
  const double w1 = drag_wen_yu(q);
  q.w = Real(20);
  EXPECT_NEAR(double(drag_wen_yu(q)) / w1, 2, tol);
}

void check_momentum(const std::string& integration) {
  Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_column_2d.toml",
                     {"dp=soil_height/20", "coupling.drag_integration=" + integration});
  System<2> sim(c);
  Particles<2>& P = sim.particle_views();
  // a shear flow of the water through the soil, so the drag is far from zero
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  for (int i = P.fluid_begin(); i < P.fluid_end(); ++i) {
    v(i, 0) = Real(0.05 * std::sin(20 * x(i, 1)));
    v(i, 1) = Real(0.02 * std::cos(30 * x(i, 0)));
  }
  Kokkos::deep_copy(P.v, v);
  sim.initialise();
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) sim.advance(sim.next_dt());
    auto F = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.coupling_force);
    double sum[2] = {0, 0}, mag = 0, soil_mag = 0;
    for (int i = P.soil_begin(); i < P.fluid_end(); ++i)
      for (int a = 0; a < 2; ++a) {
        sum[a] += F(i, a);
        mag += std::fabs(F(i, a));
        if (i < P.soil_end()) soil_mag += std::fabs(F(i, a));
      }
    std::printf("%s, %s: |sum F| = %.3g, %.3g of sum |F| = %.4g N\n", integration.c_str(),
                pass ? "after a step" : "at start", std::hypot(sum[0], sum[1]), std::hypot(sum[0], sum[1]) / mag, mag);
    EXPECT_GT(soil_mag, 0);
    EXPECT_LT(std::hypot(sum[0], sum[1]), tol * mag);
  }
}

TEST(CouplingMomentum, ExplicitDragSumsToZero) { check_momentum("explicit"); }
TEST(CouplingMomentum, ImplicitDragSumsToZero) { check_momentum("implicit"); }

// The soil sub-steps extrapolate the soil's stress to the walls (Adami): walls with soil just beside
// them carry its compression, walls away from it none and their own velocity as the soil's ghost
// velocity (the sub-steps skip those walls' scans: AdamiWall). Landslide case 1 at a coarse
// spacing, after one multi-rate step (the walls' soil fields are the last sub-step's); near and
// far are measured with a margin against the sub-step's own positions; the ghost velocity is
// checked on the walls at rest.
TEST(CouplingWalls, SubStepWallsCarrySoilStressOnlyBesideSoil) {
  Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml", {"dp=0.008"});
  System<2> sim(c);
  sim.initialise();
  sim.advance(sim.next_dt());
  ASSERT_GT(sim.last_substeps(), 1);
  const Particles<2>& P = sim.particle_views();
  const double support = std::sqrt(double(sim.grid().support2));
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
  auto vg = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.vg_soil);
  auto sigma = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.sigma);
  int near = 0, far = 0;
  for (int w = 0; w < P.n_wall; ++w) {
    double d2 = 1e300;
    for (int j = P.soil_begin(); j < P.soil_end(); ++j)
      d2 = std::min(d2, std::pow(x(w, 0) - x(j, 0), 2) + std::pow(x(w, 1) - x(j, 1), 2));
    const double d = std::sqrt(d2), mean = (sigma(w, 0) + sigma(w, 1) + sigma(w, 2)) / 3;
    if (d > 1.5 * support) {
      ++far;
      for (int k = 0; k < 6; ++k) ASSERT_EQ(sigma(w, k), 0) << "wall " << w << " component " << k;
      // (the gate moves: its velocity now is the step's end's, vg_soil the last sub-step's)
      if (v(w, 0) == 0 && v(w, 1) == 0) {
        for (int a = 0; a < 2; ++a) ASSERT_EQ(vg(w, a), 0) << "wall " << w;
      }
    } else if (d < 0.5 * support) {
      ++near;
      EXPECT_LT(mean, 0) << "wall " << w << " beside soil carries no compression";
    }
  }
  std::printf("%d walls: %d beside soil, %d away from it (%d sub-steps)\n", P.n_wall, near, far, sim.last_substeps());
  EXPECT_GT(near, 5);
  EXPECT_GT(far, 10 * near);
}

}  // namespace
}  // namespace geosph

namespace geosph {
namespace {

// The pore water's continuity (sph/fluid_gather.hpp) on the falling-head permeameter's start
// (dp = 5 mm: reservoirs of clear water, mass rho_w dp^2, beside a plug of pore water, n rho_w
// dp^2), every water and wall particle given the linear velocity v = L x (walls also as their
// extrapolated vg), density diffusion off. The exact rate is d rho~ / dt = -rho~ tr L at every
// particle. The corrected form is exact for a linear field wherever the moment matrix is
// invertible: at the free surfaces, beside the walls and across the plug's faces alike (gate 1e-9
// of rho~ |tr L|). The mass form is exact only where the neighbours' mass per volume is uniform:
// across the faces (masses 2.5x apart) it is off by O(1).
TEST(PoreWaterContinuity, CorrectedFormIsExactForALinearFieldAcrossAPorosityStep) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/falling_head_2d.toml",
                          {"dp=0.005", "sph.density_diffusion=none"}));
  sim.initialise();  // the neighbours, the porosity, the walls' state
  auto& P = sim.particle_views();
  ASSERT_TRUE(P.coupling_fields);
  const double L[2][2] = {{0.3, -0.7}, {1.1, 0.5}}, trace = L[0][0] + L[1][1];
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
  auto vg = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.vg);
  for (int i = 0; i < P.n; ++i)
    for (int a = 0; a < 2; ++a) {
      v(i, a) = Real(L[a][0] * x(i, 0) + L[a][1] * x(i, 1));
      vg(i, a) = v(i, a);
    }
  Kokkos::deep_copy(P.v, v);
  Kokkos::deep_copy(P.vg, vg);
  auto worst = [&](bool corrected, double& at_faces) {
    SphParams<2> prm = sim.sph_params();
    prm.corrected_continuity = corrected;
    FluidScratch scratch;
    scratch.lanes = false;
    compute_fluid_rates(P, sim.grid(), sim.fluid_table(), sim.wall_table(), prm, scratch);
    auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.drho);
    auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.rho);
    double e = 0;
    at_faces = 0;
    for (int i = P.fluid_begin(); i < P.fluid_end(); ++i) {
      const double exact = -double(rho(i)) * trace;
      const double err = std::fabs(double(drho(i)) - exact) / std::fabs(exact);
      e = std::max(e, err);
      const double xi = x(i, 0);
      if (x(i, 1) < 0.04 && (std::fabs(xi - 0.05) < 0.01 || std::fabs(xi - 0.15) < 0.01))
        at_faces = std::max(at_faces, err);
    }
    return e;
  };
  double faces_corrected = 0, faces_mass = 0;
  const double corrected = worst(true, faces_corrected), mass = worst(false, faces_mass);
  std::printf("linear field: worst relative error of d rho~ / dt, corrected %.2e (at the faces %.2e), "
              "mass form %.2e (at the faces %.2e)\n",
              corrected, faces_corrected, mass, faces_mass);
  const double gate = std::is_same<Real, double>::value ? 1e-9 : 1e-4;
  EXPECT_LT(corrected, gate);
  EXPECT_GT(faces_mass, 0.05) << "the mass form should miss across the faces (else this case tests nothing)";
}

}  // namespace
}  // namespace geosph
