// The 2D soil gather as SIMD lanes across particles (soil/soil_lanes.hpp) against the gather it
// replaces over the same rows (the SIMD rows, soil/soil_gather.hpp): the same pairs, summed in
// another order, so the density rates, accelerations, stress rates and plastic strain rates agree
// to rounding. A lane reading the wrong neighbour, field or mask, or a block's particles mixed up,
// moves them by O(1).
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "case/case.hpp"
#include "neighbour/row_collect_simd.hpp"
#include "sim/system.hpp"
#include "soil/soil_rates.hpp"
#include "support/relative_gap.hpp"

namespace geosph {
namespace {

struct Rates {
  std::vector<double> drho, a, dsigma, deps_p;
};

Rates rates(System<2>& sim, SoilScratch& scratch) {
  auto& P = sim.particle_views();
  compute_soil_rates(P, sim.grid(), sim.soil_table(), sim.wall_table(), sim.sph_params(), scratch);
  auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.drho);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.a);
  auto ds = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.dsigma);
  auto dp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.deps_p);
  Rates r;
  for (int i = P.soil_begin(); i < P.soil_end(); ++i) {
    r.drho.push_back(drho(i));
    for (int c = 0; c < 2; ++c) r.a.push_back(a(i, c));
    for (int c = 0; c < 6; ++c) r.dsigma.push_back(ds(i, c));
    r.deps_p.push_back(dp(i));
  }
  return r;
}

Rates rates(System<2>& sim, bool lanes) {
  SoilScratch scratch;
  scratch.lanes = lanes;
  return rates(sim, scratch);
}

void expect_lanes_match_rows(System<2>& sim) {
  if (!GEOSPH_ROW_COLLECT_SIMD || !std::is_same<Real, double>::value)
    GTEST_SKIP() << "the lanes need AVX-512 and double precision (this build runs the SIMD rows alone)";
  ASSERT_GE(sim.grid().rows, sim.particle_views().n) << "every particle needs a Verlet row for the lanes to run";
  const Rates rows = rates(sim, false), lanes = rates(sim, true);
  ASSERT_EQ(lanes.a.size(), rows.a.size());
  EXPECT_NE((sim.particle_views().soil_end() - sim.particle_views().soil_begin()) % 8, 0)
      << "the case should end in a partial block (the gather the lanes replace)";
  // rounding only: a few dozen roundings a sum, each of relative size 1e-16
  const double e_drho = relative_gap(lanes.drho, rows.drho), e_a = relative_gap(lanes.a, rows.a);
  const double e_s = relative_gap(lanes.dsigma, rows.dsigma), e_p = relative_gap(lanes.deps_p, rows.deps_p);
  EXPECT_LT(e_drho, 1e-12);
  EXPECT_LT(e_a, 1e-12);
  EXPECT_LT(e_s, 1e-12);
  EXPECT_LT(e_p, 1e-12);
  std::printf("lanes against rows: density rate %.2e, acceleration %.2e, stress rate %.2e, plastic strain rate %.2e\n",
              e_drho, e_a, e_s, e_p);
}

// The column collapse 300 steps in: soil failing and flowing over the floor, walls behind and
// under it (the scalar pass the lanes flag), a free surface.
TEST(SoilLanes, MatchTheRowGatherInAColumnCollapse) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/column_collapse_2d.toml", {"dp=width / 41"}));
  sim.initialise();
  for (int s = 0; s < 300; ++s) sim.advance(sim.next_dt());
  expect_lanes_match_rows(sim);
}

// Soil in water (landslide case 1 at 8 mm, one step in): the soil rows hold water, which the soil
// gather skips, and the soil walls take the soil's own wall velocities.
TEST(SoilLanes, MatchTheRowGatherWithWaterInTheRows) {
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml", {"dp=0.008"}));
  sim.initialise();
  sim.advance(sim.next_dt());
  ASSERT_TRUE(sim.particle_views().coupling_fields);
  expect_lanes_match_rows(sim);
}

// The lanes load whole blocks of records, masked-out ones (the water in soil rows) and the spare
// ones past the particles included, and select the law's terms by mask. A NaN there must not
// reach the rates: a multiply by the mask instead of a select would spread it (0 x NaN = NaN).
TEST(SoilLanes, NaNInMaskedOutAndSpareRecordsLeavesTheRates) {
  if (!GEOSPH_ROW_COLLECT_SIMD || !std::is_same<Real, double>::value)
    GTEST_SKIP() << "the lanes need AVX-512 and double precision";
  System<2> sim(load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml", {"dp=0.008"}));
  sim.initialise();
  sim.advance(sim.next_dt());
  SoilScratch scratch;
  const Rates clean = rates(sim, scratch);  // records zeroed when allocated
  ASSERT_GT(scratch.records.extent(0), 0u);
  Kokkos::deep_copy(scratch.records, std::numeric_limits<Real>::quiet_NaN());
  const Rates poisoned = rates(sim, scratch);
  EXPECT_EQ(mismatches(poisoned.drho, clean.drho), 0u) << "drho";
  EXPECT_EQ(mismatches(poisoned.a, clean.a), 0u) << "a";
  EXPECT_EQ(mismatches(poisoned.dsigma, clean.dsigma), 0u) << "dsigma";
  EXPECT_EQ(mismatches(poisoned.deps_p, clean.deps_p), 0u) << "deps_p";
}

}  // namespace
}  // namespace geosph
