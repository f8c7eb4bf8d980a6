// The Verlet rows change nothing but the order of the neighbour sums: on a moving state (a case
// 150 steps in, run with rows, so the rows are some steps old), one evaluation of the fluid, soil
// and coupling passes through the rows agrees with one through a fresh cell scan to rounding
// (relative 1e-11 of each field's largest value; a missed or extra neighbour changes a particle's
// rates by ~1e-2 of it). Cases: the 2D dam break (water, walls), the 2D column collapse (soil,
// friction walls), the landslide of Viroulet et al. case 1 at 4 mm (soil and water coupled, the
// gate lifting) and the 3D dam break (a periodic axis; in 3D the rows are summed as SIMD loops
// over padded rows, cell_grid.hpp, against the cell scan's scalar loop), with one fluid material
// and with two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "case/case.hpp"
#include "sim/system.hpp"
#include "support/relative_gap.hpp"

namespace geosph {
namespace {

// The first n rows of a View, row by row, read through the mirror's own indexing (a CUDA
// build's Views are LayoutLeft: their data() is column after column).
template <class V>
std::vector<double> host_copy(const V& view, int n) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  std::vector<double> out;
  if constexpr (int(V::rank) == 1) {
    for (int i = 0; i < n; ++i) out.push_back(double(h(i)));
  } else {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < int(h.extent(1)); ++k) out.push_back(double(h(i, k)));
  }
  return out;
}

template <int D>
void check_case(const std::string& name, const std::vector<std::string>& sets) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/" + name, sets);
  System<D> sim(c);
  sim.initialise();
  for (int k = 0; k < 150; ++k) sim.advance(sim.next_dt());
  ASSERT_GE(sim.neighbour_row_builds(), 1);
  std::printf("%s: %ld row builds in 150 steps\n", name.c_str(), sim.neighbour_row_builds());
  Particles<D>& P = sim.particle_views();
  const int n = P.n;
  auto fields = [&]() {
    std::vector<std::vector<double>> f = {host_copy(P.a, n), host_copy(P.drho, n)};
    if (P.soil_fields) f.push_back(host_copy(P.dsigma, n));
    if (P.coupling_fields) f.push_back(host_copy(P.coupling_force, n));
    return f;
  };
  // one evaluation through the rows (as the run does), then the same state through a cell scan;
  // the friction walls' load is state the evaluation updates: both start from the same
  ScalarView load;
  if (P.soil_fields) {
    load = ScalarView("load", P.friction_load.extent(0));
    Kokkos::deep_copy(load, P.friction_load);
  }
  sim.evaluate_forces_for_test();
  const auto with_rows = fields();
  CellGrid<D>& g = sim.grid();
  ASSERT_EQ(g.rows, n);
  const int rows = g.rows;
  g.rows = 0;
  build_cell_list(g, P.x, n);
  if (P.soil_fields) Kokkos::deep_copy(P.friction_load, load);
  sim.evaluate_forces_for_test(false);
  const auto with_cells = fields();
  g.rows = rows;
  const char* names[] = {"acceleration", "density rate", "stress rate", "coupling force"};
  for (std::size_t f = 0; f < with_rows.size(); ++f) {
    const double gap = relative_gap(with_cells[f], with_rows[f]);  // relative to the rows' values
    std::printf("%s: %s through the rows vs a cell scan, largest gap %.2e of its largest value\n",
                name.c_str(), names[f], gap);
    EXPECT_LT(gap, 1e-11) << name << ": " << names[f];
  }
}

TEST(NeighbourRows, SameRatesAsACellScan) {
  check_case<2>("dam_break_2d.toml", {"dp=a/25"});
  check_case<2>("column_collapse_2d.toml", {});
  check_case<2>("landslide_wave_case1_2d.toml", {"dp=0.004"});
  check_case<3>("dam_break_3d.toml", {"dp=a/14"});
  // a second (unused) fluid material: the fluid law's general form, which reads each neighbour's
  // material (one fluid and no sieve wall take the form that does not)
  check_case<3>("dam_break_3d.toml",
                {"dp=a/14", "materials.oil.model=\"tait\"", "materials.oil.density=900", "materials.oil.gamma=7"});
}

}  // namespace
}  // namespace geosph
