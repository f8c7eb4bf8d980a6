// The water gather as SIMD lanes across particles (sph/fluid_lanes.hpp) against the gather it
// replaces over the same rows (2D: the scalar loop, 3D: the SIMD rows; water alone, and water in soil): the same pairs in the same order, so the density rates and
// accelerations agree to rounding (the lanes contract other products into FMAs). A lane reading
// the wrong neighbour, field or mask, or a block's particles mixed up, moves them by O(1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "case/case.hpp"
#include "neighbour/row_collect_simd.hpp"
#include "sim/system.hpp"
#include "sph/fluid_rates.hpp"
#include "support/relative_gap.hpp"

namespace geosph {
namespace {

struct Rates {
  std::vector<double> drho, a, grad_p;  // grad_p: soil and water in one case
};

template <int D>
Rates rates(System<D>& sim, FluidScratch& scratch) {
  auto& P = sim.particle_views();
  compute_fluid_rates(P, sim.grid(), sim.fluid_table(), sim.wall_table(), sim.sph_params(), scratch);
  auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.drho);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.a);
  Rates r;
  for (int i = P.fluid_begin(); i < P.fluid_end(); ++i) {
    r.drho.push_back(drho(i));
    for (int c = 0; c < D; ++c) r.a.push_back(a(i, c));
  }
  if (P.coupling_fields) {
    auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.grad_p);
    for (int i = P.fluid_begin(); i < P.fluid_end(); ++i)
      for (int c = 0; c < D; ++c) r.grad_p.push_back(g(i, c));
  }
  return r;
}

template <int D>
Rates rates(System<D>& sim, bool lanes) {
  FluidScratch scratch;
  scratch.lanes = lanes;
  return rates(sim, scratch);
}

// tail: the case's water should end in a partial block (the scalar tail).
template <int D>
void expect_lanes_match_scalar(System<D>& sim, bool tail = true) {
  if (!GEOSPH_ROW_COLLECT_SIMD || !std::is_same<Real, double>::value)
    GTEST_SKIP() << "the lanes need AVX-512 and double precision (this build runs the scalar gather alone)";
  ASSERT_GE(sim.grid().rows, sim.particle_views().n) << "every particle needs a Verlet row for the lanes to run";
  const Rates scalar = rates(sim, false), lanes = rates(sim, true);
  ASSERT_EQ(lanes.a.size(), scalar.a.size());
  if (tail) {
    EXPECT_NE((sim.particle_views().fluid_end() - sim.particle_views().fluid_begin()) % 8, 0)
        << "the case should end in a partial block (the scalar tail)";
  }
  // rounding only: a few hundred roundings a sum, each of relative size 1e-16 (measured 4e-16 to 2e-14)
  const double e_drho = relative_gap(lanes.drho, scalar.drho), e_a = relative_gap(lanes.a, scalar.a);
  EXPECT_LT(e_drho, 1e-12);
  EXPECT_LT(e_a, 1e-12);
  std::printf("lanes against scalar: density rate %.2e, acceleration %.2e (relative to the largest)\n", e_drho, e_a);
  if (sim.particle_views().coupling_fields) {
    const double e_g = relative_gap(lanes.grad_p, scalar.grad_p);
    EXPECT_LT(e_g, 1e-12);
    std::printf("  pressure gradient %.2e\n", e_g);
  }
}

// The dam break at a / 25 after 150 steps: the column is falling and spreading, water against the
// walls (no-slip: Adami velocities) and a free surface.
TEST(FluidLanes, MatchTheScalarGatherInADamBreak) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_2d.toml", {"dp=a/25"}));
  sim.initialise();
  for (int s = 0; s < 150; ++s) sim.advance(sim.next_dt());
  expect_lanes_match_scalar(sim);
}

// A water layer periodic along x on a floor, with a velocity field that crosses the seam (the
// lanes' minimum image) and masses that vary by particle (each lane must read its neighbour's).
TEST(FluidLanes, MatchTheScalarGatherAcrossAPeriodicSeam) {
  std::filesystem::create_directories(GEOSPH_TEST_OUTPUT);
  const std::string path = std::string(GEOSPH_TEST_OUTPUT) + "/fluid_lanes_periodic.toml";
  {
    std::ofstream f(path);
    // 42 x 17 = 714 water particles: blocks of 8 and a partial one
    f << "dimension = 2\ndp = \"0.2 / 42\"\ngravity = [0.0, -9.81]\n"
      << "[geometry.layer]\ntype = \"box\"\nkind = \"fluid\"\nmaterial = \"water\"\n"
      << "min = [0.0, 0.0]\nmax = [0.2, \"17 * dp\"]\n"
      << "[geometry.floor]\ntype = \"box\"\nkind = \"wall\"\nmaterial = \"floor\"\n"
      << "min = [0.0, \"-3 * dp\"]\nmax = [0.2, 0.0]\n"
      << "[materials.water]\nmodel = \"tait\"\ndensity = 1000.0\ngamma = 7.0\nc0 = 10.0\n"
      << "[materials.floor]\nmodel = \"wall\"\nboundary = \"no_slip\"\n"
      << "[sph]\nkernel = \"wendland\"\nh_over_dp = 1.3\nalpha = 0.1\ndensity_diffusion = \"fourtakas\"\n"
      << "[time]\nend = 1.0\n[domain]\nmin = [0.0, -0.015]\nmax = [0.2, 0.3]\nperiodic = [true, false]\n";
  }
  System<2> sim(load_case(path, {}));
  auto& P = sim.particle_views();
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.v);
  auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.m);
  for (int i = 0; i < P.n; ++i) m(i) *= Real(1 + 0.05 * std::sin(0.7 * i));
  Kokkos::deep_copy(P.m, m);
  const double k = 2 * M_PI / 0.2;
  for (int i = P.fluid_begin(); i < P.fluid_end(); ++i) {
    v(i, 0) = Real(0.3 * std::sin(k * x(i, 0)) * (1 + x(i, 1) / 0.1));
    v(i, 1) = Real(0.2 * std::cos(k * x(i, 0)) * x(i, 1) / 0.1);
  }
  Kokkos::deep_copy(P.v, v);
  sim.initialise();
  for (int s = 0; s < 20; ++s) sim.advance(sim.next_dt());
  expect_lanes_match_scalar(sim);
}

// Soil and water in one case (the porous law: superficial density, porosity, the pressure
// gradient the soil reads): landslide case 1 at dp = 8 mm after one multi-rate step, the soil
// block on its slope with water in its pores and the flume's water beside it.
TEST(FluidLanes, MatchTheScalarGatherWithSoilInTheWater) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml", {"dp=0.008"}));
  sim.initialise();
  sim.advance(sim.next_dt());
  ASSERT_TRUE(sim.particle_views().coupling_fields);
  expect_lanes_match_scalar(sim);
}

// 3D: the dam break slab (periodic across its depth) 100 steps in, and the submerged soil column
// (soil and water) one step in; the reference is the 3D gather over SIMD rows.
TEST(FluidLanes, MatchTheRowGatherInA3DDamBreak) {
  System<3> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_3d.toml", {"dp=a/16"}));
  sim.initialise();
  for (int s = 0; s < 100; ++s) sim.advance(sim.next_dt());
  expect_lanes_match_scalar(sim, false);  // whole blocks (the submerged column has a tail)
}

TEST(FluidLanes, MatchTheRowGatherWithSoilInTheWater3D) {
  System<3> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/submerged_column_3d.toml", {}));
  sim.initialise();
  sim.advance(sim.next_dt());
  ASSERT_TRUE(sim.particle_views().coupling_fields);
  expect_lanes_match_scalar(sim);
}

// The lanes load whole blocks of records (the spare ones past the particles included) and select
// the law's terms by mask: a NaN in a record no lane reads must not reach the rates (a multiply by
// the mask instead of a select would spread it). Water in soil (the porous law) and a 3D slab.
template <int D>
void expect_nan_records_ignored(System<D>& sim) {
  if (!GEOSPH_ROW_COLLECT_SIMD || !std::is_same<Real, double>::value)
    GTEST_SKIP() << "the lanes need AVX-512 and double precision";
  FluidScratch scratch;
  const Rates clean = rates(sim, scratch);  // records zeroed when allocated
  ASSERT_GT(scratch.records.extent(0), 0u);
  Kokkos::deep_copy(scratch.records, std::numeric_limits<Real>::quiet_NaN());
  const Rates poisoned = rates(sim, scratch);
  EXPECT_EQ(mismatches(poisoned.drho, clean.drho), 0u) << "drho";
  EXPECT_EQ(mismatches(poisoned.a, clean.a), 0u) << "a";
  if (sim.particle_views().coupling_fields) {
    EXPECT_EQ(mismatches(poisoned.grad_p, clean.grad_p), 0u) << "grad_p";
  }
}

TEST(FluidLanes, NaNInSpareRecordsLeavesTheRates) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml", {"dp=0.008"}));
  sim.initialise();
  sim.advance(sim.next_dt());
  expect_nan_records_ignored(sim);
  System<3> slab(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_3d.toml", {"dp=a/16"}));
  slab.initialise();
  expect_nan_records_ignored(slab);
}

}  // namespace
}  // namespace geosph
