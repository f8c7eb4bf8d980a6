// Region filling: the lattice that follows a ground surface ([lattice] surface).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "case/case.hpp"
#include "geometry/fill.hpp"
#include "support/case_error.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

const std::string model_03 = std::string(GEOSPH_SOURCE_DIR) + "/cases/water_film/model_03_2d.toml";

double ground(double x) {  // Model 03's surface: flat, 10 % from 2.9 to 22.9 m, flat
  return 3.375 + 0.1 * std::min(std::max(x - 2.9, 0.0), 20.0);
}

struct Column {
  double top = -1e300, soil_bottom = 1e300, wall_top = -1e300;
  std::map<int, int> rows;  // soil material -> particles
};

std::map<long long, Column> columns_of(const HostParticles& hp, double dp) {
  std::map<long long, Column> cols;
  for (std::size_t i = 0; i < hp.size(); ++i) {
    const double x = hp.x[i][0], y = hp.x[i][1];
    if (x < 0 || x > 25.8) continue;  // the side walls
    Column& c = cols[std::llround(x / dp - 0.5)];
    if (hp.kind[i] == 0) c.wall_top = std::max(c.wall_top, y);
    if (hp.kind[i] != 1) continue;
    c.top = std::max(c.top, y);
    c.soil_bottom = std::min(c.soil_bottom, y);
    ++c.rows[hp.material[i]];
  }
  return cols;
}

TEST(Fill, LatticeFollowsTheGroundSurface) {
  const Case c = load_case(model_03, {});
  ASSERT_FALSE(c.lattice_surface.empty());
  const double dp = c.dp, tol = 1e-9;
  const auto cols = columns_of(fill_regions(c, 3), dp);
  ASSERT_EQ(cols.size(), 258u);
  for (const auto& kv : cols) {
    const Column& col = kv.second;
    const double x = (kv.first + 0.5) * dp;
    EXPECT_NEAR(ground(x) - col.top, 0.5 * dp, tol) << "column at x = " << x;    // top row dp/2 below the ground
    EXPECT_NEAR(col.soil_bottom - col.wall_top, dp, tol) << "column at x = " << x;  // the floor stays dp below
    EXPECT_GT(col.wall_top + 0.5 * dp, -0.5 * dp);  // the floor's surface within dp/2 of y = 0
    EXPECT_LT(col.wall_top + 0.5 * dp, 0.5 * dp + tol);
    ASSERT_EQ(col.rows.size(), 3u);  // sand, film, cap
    // the cap (1.5 m = 15 dp) and the film (3 dp) hold the same rows in every column
    for (const auto& m : col.rows) {
      if (c.soils[m.first].name == "cap") {
        EXPECT_EQ(m.second, 15) << "x = " << x;
      }
      if (c.soils[m.first].name == "film") {
        EXPECT_EQ(m.second, 3) << "x = " << x;
      }
    }
  }
}

TEST(Fill, PlainLatticeMakesTheSlopeAStaircase) {
  Case c = load_case(model_03, {});
  c.lattice_surface.clear();
  double lo = 1e300, hi = -1e300;
  for (const auto& kv : columns_of(fill_regions(c, 3), c.dp)) {
    const double x = (kv.first + 0.5) * c.dp, gap = ground(x) - kv.second.top;
    lo = std::min(lo, gap);
    hi = std::max(hi, gap);
  }
  EXPECT_GT(hi - lo, 0.8 * c.dp);  // the top row's gap to the ground runs through a whole row
}

std::string error_of(const std::vector<std::string>& sets) { return case_error(model_03, sets); }

TEST(Fill, BadSurfacesAreNamed) {
  EXPECT_NE(error_of({"lattice.surface=[[0.0, 1.0]]"}).find("lattice.surface"), std::string::npos);
  EXPECT_NE(error_of({"lattice.surface=[[1.0, 1.0], [0.0, 2.0]]"}).find("must increase"), std::string::npos);
  EXPECT_NE(error_of({"lattice.surfac=[[0.0, 1.0], [1.0, 2.0]]"}).find("lattice.surfac"), std::string::npos);
}

}  // namespace
}  // namespace geosph
