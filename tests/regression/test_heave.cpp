// Seepage heave (cases/heave_2d.toml, issue 13 test 4): a periodic layer of beads on a sieve floor,
// water pushed up through it by a piston whose speed grows linearly after the layer has settled
// (t = 0.2 s). Piezometers (pressure probes) are zeroed at rest (t in [0.1, 0.2] s), so what they
// read is the excess head of the flow. Asserts, against Terzaghi's heave:
//   1. the layer stays put below the critical gradient: the lower half's mean uplift stays under
//      0.02 dp while the piston's q < 0.8 q_c;
//   2. it lifts (the lower half's mean uplift rate first exceeds 5 % of q_c; the surface rows
//      loosen earlier, so they are not used) when the gradient across it, from the piezometers
//      under the sieve and in the water above, is i_c = gamma' / gamma_w = 0.90 within 5 %;
//   3. before heave (0.3 <= q / q_c <= 0.6) sigma'_v at mid-depth is -(gamma' - i gamma_w) z
//      within 3 %, i the interior pressure gradient (water in the middle half of the layer,
//      fitted per snapshot);
//   4. over the same window, q = K i within 3 % (the gate), i the head loss across the
//      layer (the piezometers under the sieve and above it) and q the flux through the layer (the
//      water's volume flux relative to the soil, per snapshot), as a permeameter measures its
//      outflow. The piston's speed is not that flux: the weakly compressible water below and in
//      the layer stores a few per cent of it while its pressure rises (c0 ~ 20 m/s), which read
//      as K +3.3 % (printed; docs/validation/saturated_soil.md).
// Printed, not asserted: K from the interior gradient with the middle half's flux, and K from the
// piston's speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"
#include "sim/wall_motion_from_case.hpp"
#include "support/run_snapshots.hpp"

namespace geosph {
namespace {

TEST(Heave, DarcyBeforeHeaveAndLiftAtTheCriticalGradient) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/heave_2d.toml", {});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/heave";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  ASSERT_EQ(r.status, 0);
  const double Hs = 0.1, n0 = 0.4, Gs = 2.5, gw = 1000 * 9.81, K = 0.01;
  const double gamma_b = (1 - n0) * (Gs - 1) * gw, i_c = gamma_b / gw, q_c = i_c * K;

  ASSERT_EQ(c.motions.size(), 1u);
  const WallMotion pump = wall_motion_from_case(c.motions[0]);
  auto q_at = [&pump](double t) {
    double d, v, a;
    pump.state(t, d, v, a);
    return v;
  };
  auto column = [&r](const char* name) {
    for (std::size_t k = 0; k < r.probe_names.size(); ++k)
      if (r.probe_names[k] == name) return int(k) + 1;
    ADD_FAILURE() << "no probe " << name;
    return 1;
  };
  const int c_ch = column("p_chamber"), c_ab = column("p_above");
  double zero[4] = {0, 0, 0, 0};
  int nz = 0;
  for (const auto& row : r.probes)
    if (row[0] >= 0.1 && row[0] <= pump.start) {
      zero[2] += row[c_ch], zero[3] += row[c_ab];
      ++nz;
    }
  ASSERT_GT(nz, 0);
  for (double& z : zero) z /= nz;
  auto i_global = [&](const std::vector<double>& row) {
    return ((row[c_ch] - zero[2]) - (row[c_ab] - zero[3])) / (gw * Hs);
  };

  // per snapshot: the lower half's mean uplift, the interior pressure gradient (least squares over
  // the water in the middle half of the layer), sigma'_yy on the rows within 0.05 Hs of mid-depth
  // and the flux through the layer and through its middle half: the water's volume flux relative
  // to the soil, q = (sum V_j u_j - v_s sum V_j) / (W H), V_j = m_j n_j / rho~_j the water volume a
  // particle carries, v_s the soil's mean velocity in the same band
  std::vector<double> times, uplift, grad, sv_mid, z_mid, q_layer, q_middle;
  const double W = c.domain_max[0] - c.domain_min[0];  // the periodic width
  for_each_run_snapshot(opt.out_dir, 1, [&](const SnapshotData& s) {
    double u = 0, sy = 0, sz = 0, wy = 0, wp = 0, wyy = 0, wyp = 0;
    int nu = 0, ns = 0, nw = 0;
    double Vu[2] = {0, 0}, Vw[2] = {0, 0}, vs[2] = {0, 0};
    int n_s[2] = {0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double y = s.x()[3 * i + 1], vy = s.v()[3 * i + 1];
      const bool layer = y > 0 && y < Hs, middle = y > 0.25 * Hs && y < 0.75 * Hs;
      if (s.kind()[i] == int(Kind::Fluid) && layer) {
        const double V = s.m()[i] * s.porosity()[i] / s.rho()[i];
        for (int b = 0; b < 2; ++b)
          if (b == 0 || middle) Vu[b] += V * vy, Vw[b] += V;
      }
      if (s.kind()[i] == int(Kind::Soil) && layer)
        for (int b = 0; b < 2; ++b)
          if (b == 0 || middle) vs[b] += vy, ++n_s[b];
      if (s.kind()[i] == int(Kind::Fluid) && middle) {
        wy += y, wp += s.p()[i], wyy += y * y, wyp += y * s.p()[i];
        ++nw;
      }
      if (s.kind()[i] != int(Kind::Soil)) continue;
      const double Y = s.reference()[3 * i + 1];
      if (Y < 0.5 * Hs) u += y - Y, ++nu;
      if (std::fabs(Y - 0.5 * Hs) <= 0.05 * Hs) {
        sy += s.stress()[6 * i + 3];  // yy (Tensor6 order xx xy xz yy yz zz)
        sz += Hs - Y;
        ++ns;
      }
    }
    ASSERT_GT(nu, 0);
    ASSERT_GT(ns, 0);
    ASSERT_GT(nw, 2);
    ASSERT_GT(n_s[1], 0);
    q_layer.push_back((Vu[0] - vs[0] / n_s[0] * Vw[0]) / (W * Hs));
    q_middle.push_back((Vu[1] - vs[1] / n_s[1] * Vw[1]) / (W * 0.5 * Hs));
    times.push_back(s.time);
    uplift.push_back(u / nu);
    grad.push_back(-(nw * wyp - wy * wp) / (nw * wyy - wy * wy));  // -dp/dy
    sv_mid.push_back(sy / ns);
    z_mid.push_back(sz / ns);
  });
  ASSERT_GT(times.size(), 10u);
  // the at-rest gradient (hydrostatic, as the discretisation has it) zeroes the interior piezometers
  double g0 = 0;
  int n0g = 0;
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] >= 0.1 && times[k] <= pump.start) g0 += grad[k], ++n0g;
  ASSERT_GT(n0g, 0);
  g0 /= n0g;
  // the probes' row nearest a snapshot (both are written at the first step past their times)
  auto probe_row = [&r](double t) -> const std::vector<double>& {
    std::size_t best = 0;
    for (std::size_t k = 1; k < r.probes.size(); ++k)
      if (std::fabs(r.probes[k][0] - t) < std::fabs(r.probes[best][0] - t)) best = k;
    return r.probes[best];
  };
  double sqq = 0, sqi = 0, sv_run = 0, sv_th = 0, hq = 0, hi = 0;
  int n_sv = 0;
  double still = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double q = q_at(times[k]), i_in = (grad[k] - g0) / gw;
    if (q < 0.8 * q_c) still = std::max(still, std::fabs(uplift[k]));
    if (q >= 0.3 * q_c && q <= 0.6 * q_c) {
      const double i_head = i_global(probe_row(times[k]));
      sqq += q_middle[k] * q_middle[k], sqi += q_middle[k] * i_in;
      hq += q_layer[k] * q_layer[k], hi += q_layer[k] * i_head;
      sv_run += sv_mid[k], sv_th += -(gamma_b - i_in * gw) * z_mid[k];
      ++n_sv;
    }
  }
  ASSERT_GT(n_sv, 0);
  const double K_run = sqq / sqi;
  double t_lift = -1;
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    const double rate = (uplift[k + 1] - uplift[k - 1]) / (times[k + 1] - times[k - 1]);
    if (times[k] > pump.start && rate > 0.05 * q_c) {
      t_lift = times[k];
      break;
    }
  }
  ASSERT_GT(t_lift, 0) << "the layer never lifted";
  ASSERT_GT(hi, 0);
  const double K_head = hq / hi;
  // the same with the piston's speed as q (every probe row of the window): storage included
  double pq = 0, pqi = 0;
  for (const auto& row : r.probes) {
    const double q = q_at(row[0]);
    if (q >= 0.3 * q_c && q <= 0.6 * q_c) pq += q * q, pqi += q * i_global(row);
  }
  ASSERT_GT(pqi, 0);
  const double K_piston = pq / pqi;
  double i_lift = 0, best = 1e9;
  for (const auto& row : r.probes)
    if (std::fabs(row[0] - t_lift) < best) best = std::fabs(row[0] - t_lift), i_lift = i_global(row);
  std::printf("heave: lower half's largest uplift below 0.8 q_c %.2e m (%.3f dp); lifts at t = %.3f s, q / q_c = %.3f, "
              "i = %.4f vs i_c %.4f (%+.2f %%); sigma'_v at mid-depth %.1f Pa vs %.1f "
              "(%+.2f %%); K from the layer's flux / i_head %.5f m/s (%+.2f %%) and, not gated, from the "
              "middle half's flux / i_interior %.5f m/s (%+.2f %%), from the piston's speed / i_head %.5f "
              "m/s (%+.2f %%), over 0.3-0.6 q_c\n",
              still, still / c.dp, t_lift, q_at(t_lift) / q_c, i_lift, i_c, 100 * (i_lift / i_c - 1),
              sv_run / n_sv, sv_th / n_sv, 100 * (sv_run / sv_th - 1), K_head, 100 * (K_head / K - 1), K_run,
              100 * (K_run / K - 1), K_piston, 100 * (K_piston / K - 1));
  EXPECT_LT(still, 0.02 * c.dp) << "the layer moved below the critical gradient";
  EXPECT_NEAR(i_lift, i_c, 0.05 * i_c) << "the gradient at which the layer lifts";
  EXPECT_NEAR(sv_run / sv_th, 1.0, 0.03) << "sigma'_v under upward seepage";
  EXPECT_NEAR(K_head / K, 1.0, 0.03) << "Darcy's q = K i: the layer's flux against the head loss across it";
}

}  // namespace
}  // namespace geosph
