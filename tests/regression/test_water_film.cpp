// A cohesive block on a water film over a sand bed (cases/water_film/block_on_film_2d.toml, issue
// 16): an infinite layer (periodic along the slope) under gravity tilted by theta. The film is the
// water_film models' representation, a layer of model = "film" (no shear strength), 3 dp thick.
//   Tilted 15 deg with the film: the block accelerates at g sin(theta) (2.539 m/s^2); gate 10 %
//   on the acceleration fitted to u = a t^2 / 2 over the first 0.2 s. A real 0.02 m water film
//   would resist with mu U / t <= 1e-3 * 0.51 / 0.02 = 0.026 Pa against the block's driving
//   rho g H sin(theta) = 457 Pa (6e-5): left out. The film layer's own artificial viscosity
//   (alpha = 0.05, which keeps the models' film from draining ever faster) is what slows the slide
//   here. The bed stays (< 0.1 mm).
//   Level with the film: no lateral displacement (< 0.01 mm).
//   Tilted 15 deg on the dry bed (the film layer made sand): below the sand's Drucker-Prager angle
//   phi* = atan(3 alpha_phi) = 25.7 deg (phi = 30), the bed only shears elastically and holds:
//   the block moves less than 1 % of the free slide (0.5 mm) and less than 0.1 mm over 0.1-0.2 s;
//   tilted 30 deg, past phi*, the same bed fails and the block moves more than 5 mm by 0.2 s.
// The block case runs at the models' h = 1.5 dp (at the other cases' 1.3 dp the film's viscosity,
// alpha h c / 8, is smaller: -5.6 %).
// Measured: a = g sin(theta) -9.6 % (+1.0 % with the film's alpha = 0), bed 0.068 mm; level 0; dry
// 0.08 mm at 15 deg, 19.8 mm at 30 deg
// (docs/validation/water_film.md). Four runs of ~1,100 particles, 0.2 s: about 10 s.
// And the state the four models settle from (cases/water_film/saturated_layer_2d.toml): a level
// layer of their saturated sand, water table at the surface, periodic along x, settled for 1.5 s
// and released to 2 s. Row means away from the surface and the floor (4 h), depth z from the
// soil's reference position (the water's current one):
//   p = rho_w g z                                                   within 2 %;
//   sigma'_v = gamma' z, gamma' = (1 - n)(rho_g - rho_w) g, in pairs of rows (the settled rows
//   alternate by a few % about the line): in the lower half within 3 % (the submerged column's
//   gate), and everywhere within one row's buoyancy (1 - n) rho_w g dp = 0.54 kPa, a bound on
//   what the kernel's truncation at the surface may shift;
//   the porosity of every row, the surface's too, n0 within 0.01 (the layer is uniform).
// Measured: 212 Pa (at 2.4 m), lower half 0.99 %, p 1.7 %, porosity within 0.0006 of n0. It fails
// h = 1.3 dp (lattice moment 0.974), the pore water's mass at the reference density, and the
// porosity counted against the whole open support (docs/validation/water_film.md has the figures).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

constexpr double pi = 3.14159265358979323846;

struct Series {
  std::vector<double> t, block, bed;
};

// Runs cases/water_film/NAME with the overrides, output under the tests' folder; the loaded case in c.
RunResult run_water_film_case(const std::string& name, const std::vector<std::string>& sets, const std::string& tag,
                              Case& c) {
  c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/water_film/" + name, sets);
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/water_film_" + tag;
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  EXPECT_EQ(r.status, 0);
  return r;
}

Series run_block(const std::vector<std::string>& sets, const std::string& tag) {
  Case c;
  const RunResult r = run_water_film_case("block_on_film_2d.toml", sets, tag, c);
  int kb = -1, ks = -1;
  for (std::size_t k = 0; k < r.probe_names.size(); ++k) {
    if (r.probe_names[k] == "block_u") kb = int(k);
    if (r.probe_names[k] == "bed_u") ks = int(k);
  }
  EXPECT_GE(kb, 0);
  EXPECT_GE(ks, 0);
  Series s;
  for (const auto& row : r.probes) {
    s.t.push_back(row[0]);
    s.block.push_back(row[1 + kb]);
    s.bed.push_back(row[1 + ks]);
  }
  return s;
}

double at(const Series& s, const std::vector<double>& u, double t) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (std::fabs(s.t[k] - t) < std::fabs(s.t[best] - t)) best = k;
  return u[best];
}

double largest(const std::vector<double>& u) {
  double m = 0;
  for (double v : u) m = std::max(m, std::fabs(v));
  return m;
}

TEST(WaterFilm, BlockSlidesAtGSinThetaOnTheFilm) {
  const Series s = run_block({"geometry.theta=15"}, "tilted");
  ASSERT_GE(s.t.size(), 20u);
  double num = 0, den = 0;  // least squares of u = a t^2 / 2
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    const double t2 = s.t[k] * s.t[k];
    num += s.block[k] * 0.5 * t2;
    den += 0.25 * t2 * t2;
  }
  const double a = num / den, expected = 9.81 * std::sin(15 * pi / 180);
  const double viscous = 1e-3 * (expected * 0.2) / 0.02, driving = 1800 * 9.81 * 0.1 * std::sin(15 * pi / 180);
  std::printf("block on the film at 15 deg: a = %.4f m/s^2 (g sin theta %.4f, %+.2f %%), moved %.2f mm by 0.2 s; "
              "bed %.3f mm; a real film's viscous drag would be %.3g of the driving stress\n",
              a, expected, 100 * (a / expected - 1), 1e3 * s.block.back(), 1e3 * largest(s.bed), viscous / driving);
  EXPECT_NEAR(a, expected, 0.10 * expected);
  EXPECT_LT(largest(s.bed), 1e-4) << "the bed under the film must not move";
}

TEST(WaterFilm, BlockStaysWhenLevel) {
  const Series s = run_block({"geometry.theta=0"}, "level");
  ASSERT_GE(s.t.size(), 20u);
  std::printf("block on the film, level: largest lateral displacement %.3g mm (bed %.3g mm)\n",
              1e3 * largest(s.block), 1e3 * largest(s.bed));
  EXPECT_LT(largest(s.block), 1e-5);
  EXPECT_LT(largest(s.bed), 1e-5);
}

TEST(WaterFilm, BlockHoldsOnTheDryBedBelowTheFrictionAngle) {
  const double t = std::tan(30 * pi / 180), phi_star = std::atan(3 * t / std::sqrt(9 + 12 * t * t)) * 180 / pi;
  ASSERT_GT(phi_star, 15.0);
  const Series s = run_block({"geometry.theta=15", "geometry.film_layer.material=sand"}, "dry");
  ASSERT_GE(s.t.size(), 20u);
  const double free_slide = 0.5 * 9.81 * std::sin(15 * pi / 180) * 0.04;
  const double late = std::fabs(at(s, s.block, 0.2) - at(s, s.block, 0.1));
  std::printf("block on the dry bed at 15 deg (phi* = %.1f deg): largest displacement %.3f mm (%.2f %% of the "
              "free slide), %.4f mm over 0.1-0.2 s\n",
              phi_star, 1e3 * largest(s.block), 100 * largest(s.block) / free_slide, 1e3 * late);
  EXPECT_LT(largest(s.block), 0.01 * free_slide);
  EXPECT_LT(late, 1e-4);
  // and the same bed tilted past phi* fails in shear and carries the block off
  const Series steep = run_block({"geometry.theta=30", "geometry.film_layer.material=sand"}, "dry_steep");
  std::printf("block on the dry bed at 30 deg: moved %.2f mm by 0.2 s\n", 1e3 * steep.block.back());
  EXPECT_GT(steep.block.back(), 5e-3) << "the dry bed tilted past phi* must fail";
}

// Row means of the settled saturated layer away from the surface and the floor (4 h): soil rows by
// reference position, water rows by position, z the depth below the layer's top H.
struct LayerRow {
  double n = 0, z = 0, syy = 0, sxy = 0, p = 0, vx = 0;  // sums
  double mean(double LayerRow::*f) const { return this->*f / n; }
};
struct LayerRows {
  std::map<long, LayerRow> soil, water;
  std::map<long, std::array<double, 2>> porosity;  // every soil row, the surface's too: sum, count
};

LayerRows layer_rows(const SnapshotData& s, double H, double dp, double h) {
  LayerRows L;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int kind = s.kind()[i];
    if (kind != int(Kind::Soil) && kind != int(Kind::Fluid)) continue;
    const bool soil = kind == int(Kind::Soil);
    const double y = soil ? s.reference()[3 * i + 1] : s.x()[3 * i + 1];
    const double z = H - y;
    const long key = std::lround(std::floor(y / dp));
    if (soil) {
      L.porosity[key][0] += s.porosity()[i];
      L.porosity[key][1] += 1;
    }
    if (z < 4 * h || y < 4 * h) continue;
    LayerRow& row = (soil ? L.soil : L.water)[key];
    row.n += 1;
    row.z += z;
    row.vx += s.v()[3 * i];
    if (soil) {
      row.syy -= s.stress()[6 * i + 3];  // Tensor6: xx xy xz yy yz zz
      row.sxy += s.stress()[6 * i + 1];
    } else {
      row.p += s.p()[i];
    }
  }
  return L;
}

// Mean of a soil field over a row and the next (the settled rows alternate by a few % about the line).
double pair_mean(std::map<long, LayerRow>::const_iterator it, double LayerRow::*f) {
  return (it->second.mean(f) + std::next(it)->second.mean(f)) / 2;
}

SnapshotData run_layer(const std::vector<std::string>& sets, const std::string& tag, Case* c) {
  return read_snapshot(run_water_film_case("saturated_layer_2d.toml", sets, tag, *c).last_snapshot);
}

constexpr double kLayerH = 3.2, kG = 9.81, kRhoW = 1000, kN0 = 0.45, kRhoG = 2650;

TEST(WaterFilm, SaturatedLayerCarriesItsBuoyantWeight) {
  Case c;
  const SnapshotData s = run_layer({}, "saturated_layer", &c);
  ASSERT_TRUE(s.has_porosity());
  const double H = kLayerH, g = kG, rho_w = kRhoW, n0 = kN0, dp = c.dp, h = c.h_over_dp * dp;
  const double gamma_b = (1 - n0) * (kRhoG - rho_w) * g;
  const LayerRows L = layer_rows(s, H, dp, h);
  const double row_buoyancy = (1 - n0) * rho_w * g * dp;
  double worst_abs = 0, worst_deep = 0, worst_p = 0;
  int deep = 0;
  for (auto it = L.soil.begin(); it != L.soil.end() && std::next(it) != L.soil.end(); ++it) {
    const double sv = pair_mean(it, &LayerRow::syy), z = pair_mean(it, &LayerRow::z);
    worst_abs = std::max(worst_abs, std::fabs(sv - gamma_b * z));
    if (z >= 0.5 * H) {
      worst_deep = std::max(worst_deep, std::fabs(sv / (gamma_b * z) - 1));
      ++deep;
    }
    if (std::getenv("GEOSPH_VERBOSE"))
      std::printf("  depth %.2f: sigma'_v %+.2f %% (%+.0f Pa)\n", z, 100 * (sv / (gamma_b * z) - 1), sv - gamma_b * z);
  }
  // the layer is uniform: its porosity is n0 up to the surface (a kernel sum truncated there by
  // the air above read 0.63 on the top row, and the pore water filling it was that much heavier)
  double worst_n = 0;
  for (const auto& kv : L.porosity) worst_n = std::max(worst_n, std::fabs(kv.second[0] / kv.second[1] - n0));
  for (const auto& kv : L.water)
    worst_p = std::max(worst_p, std::fabs(kv.second.mean(&LayerRow::p) / (rho_w * g * kv.second.mean(&LayerRow::z)) - 1));
  std::printf("saturated layer (dp = %.3g m, h = %.2f dp): %zu soil rows, sigma'_v worst %.0f Pa off gamma' z "
              "(one row's buoyancy %.0f Pa), lower half worst %.2f %%; %zu water rows, p worst %.2f %%; porosity of "
              "every row within %.4f of n0\n", dp, c.h_over_dp, L.soil.size(), worst_abs, row_buoyancy, 100 * worst_deep,
              L.water.size(), 100 * worst_p, worst_n);
  EXPECT_GE(L.soil.size(), 15u);
  EXPECT_GE(deep, 6);
  EXPECT_GE(L.water.size(), 15u);
  EXPECT_LT(worst_abs, row_buoyancy);
  EXPECT_LT(worst_deep, 0.03);
  EXPECT_LT(worst_p, 0.02);
  EXPECT_GE(L.porosity.size(), 30u);
  EXPECT_LT(worst_n, 0.01);
}

// The same layer as an infinite slope with the water table at its surface: gravity tilted by
// beta = atan(0.1) (Model 01's 10 %), so the water seeps parallel to the surface. Analytic
// (Terzaghi's infinite slope with parallel seepage), z the depth normal to the surface:
//   u = gamma_w z cos(beta)                                         within 2 %;
//   sigma'_n = gamma' z cos(beta)                                   within 3 % (row pairs);
//   tau' = gamma_sat z sin(beta): the skeleton carries the water's downslope weight too, through
//     the drag (without it, gamma' z sin(beta), 48 % of that)       within 5 % (row pairs);
//   the water's slip through the soil (u_w - v_s) = K sin(beta) / n  within 15 % (row mean).
// The sand takes c = 50 kPa so that it stays elastic: the at-rest state is the one checked here
// (cohesionless, with K0 = nu / (1 - nu) outside its cone, every particle yields, and 4-5 % of
// sigma' moves to the water in 2 s: docs/validation/water_film.md).
// Measured: u within 1.1 %, sigma'_n 0.6 %, tau' -2.6 %, slip -1 % (the rows scatter 15 % about it).
TEST(WaterFilm, TiltedSaturatedLayerCarriesTheSeepageForce) {
  const double beta = std::atan(0.1), g = kG;
  const std::string gravity = "gravity=[" + std::to_string(-g * std::sin(beta)) + ", " +
                              std::to_string(-g * std::cos(beta)) + "]";
  Case c;
  const SnapshotData s = run_layer({gravity, "materials.sand.c=50000.0"}, "tilted_layer", &c);
  const double H = kLayerH, rho_w = kRhoW, n0 = kN0, dp = c.dp, h = c.h_over_dp * dp;
  const double gamma_b = (1 - n0) * (kRhoG - rho_w) * g, gamma_sat = gamma_b + rho_w * g;
  const double k = 8.0e-11, mu = 1.0e-3;  // the case's Kozeny-Carman permeability (header)
  const double slip_darcy = k * rho_w * g / mu * std::sin(beta) / n0;
  const LayerRows L = layer_rows(s, H, dp, h);
  double worst_n = 0, worst_t = 0, worst_p = 0, slip = 0;
  for (auto it = L.soil.begin(); it != L.soil.end() && std::next(it) != L.soil.end(); ++it) {
    const double z = pair_mean(it, &LayerRow::z);
    worst_n = std::max(worst_n, std::fabs(pair_mean(it, &LayerRow::syy) / (gamma_b * z * std::cos(beta)) - 1));
    // downslope is -x: sigma_xy = -integral of rho g_x over the layer above = -tau'
    worst_t = std::max(worst_t, std::fabs(-pair_mean(it, &LayerRow::sxy) / (gamma_sat * z * std::sin(beta)) - 1));
  }
  int rows = 0;
  for (const auto& kv : L.water) {
    worst_p = std::max(worst_p, std::fabs(kv.second.mean(&LayerRow::p) /
                                          (rho_w * g * kv.second.mean(&LayerRow::z) * std::cos(beta)) - 1));
    const auto soil = L.soil.find(kv.first);
    if (soil == L.soil.end()) continue;
    slip += soil->second.mean(&LayerRow::vx) - kv.second.mean(&LayerRow::vx);  // downslope positive
    ++rows;
  }
  slip /= std::max(rows, 1);
  std::printf("tilted saturated layer (beta = %.2f deg): %zu soil rows, sigma'_n worst %.2f %%, tau' worst %.2f %% "
              "of gamma_sat z sin(beta); %zu water rows, u worst %.2f %%; slip %.3g m/s (K sin(beta) / n %.3g, %+.1f %%)\n",
              beta * 180 / pi, L.soil.size(), 100 * worst_n, 100 * worst_t, L.water.size(), 100 * worst_p, slip,
              slip_darcy, 100 * (slip / slip_darcy - 1));
  EXPECT_GE(L.soil.size(), 15u);
  EXPECT_GE(rows, 15);
  EXPECT_LT(worst_p, 0.02);
  EXPECT_LT(worst_n, 0.03);
  EXPECT_LT(worst_t, 0.05);
  EXPECT_NEAR(slip / slip_darcy, 1.0, 0.15);
}

}  // namespace
}  // namespace geosph
