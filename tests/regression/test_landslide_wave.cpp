// Landslide-generated wave, Viroulet et al. (2014) case 1 (cases/landslide_wave_case1_2d.toml),
// the short coarse run of issue 13 test 8: dp = 4 mm, multi-rate, to t = 0.7 s, just past the
// leading crest's passage at wg1 (0.45 m beyond the gate). Asserts that
//   - the slide enters the water: at the end most of the beads (> 60 %) lie below the still-water
//     level beyond the gate;
//   - the wave it throws raises wg1: the leading crest (the run's largest eta at wg1) is the
//     measured 1.73 cm within 15 % (the case's gate), and passes at 0.65 s within 0.1 s.
// Seed 000 (Shi et al.) ran dp = 2 mm; docs/validation/landslide_wave.md has the finer spacings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"
#include "sim/run.hpp"

namespace geosph {
namespace {

TEST(LandslideWave, Case1SlideEntersTheWaterAndRaisesWg1) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml",
                           {"dp=0.004", "time.end=0.7", "time.output_every=0.35"});
  RunOptions opt;
  opt.out_dir = std::string(GEOSPH_TEST_OUTPUT) + "/landslide_wave_case1";
  opt.quiet = true;
  const RunResult r = run_case(c, opt);
  ASSERT_EQ(r.status, 0);
  const double H = 0.148, x_gate = 0.30, measured = 0.0173, t_measured = 0.65;

  const SnapshotData s = read_snapshot(r.last_snapshot);
  int soil = 0, under = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind()[i] != int(Kind::Soil)) continue;
    ++soil;
    under += s.x()[3 * i] > x_gate && s.x()[3 * i + 1] < H;
  }
  ASSERT_GT(soil, 0);
  const double f_under = double(under) / soil;

  int col = -1;
  for (std::size_t k = 0; k < r.probe_names.size(); ++k)
    if (r.probe_names[k] == "wg1") col = int(k) + 1;  // rows: time, then the probes
  ASSERT_GE(col, 1);
  double crest = -1, t_crest = 0;
  for (const auto& row : r.probes)
    if (row[col] > crest) {
      crest = row[col];
      t_crest = row[0];
    }
  std::printf("landslide case 1, dp = 4 mm: %.0f %% of the beads under water beyond the gate; wg1 crest %.3f cm "
              "at t = %.3f s (measured %.2f cm at ~%.2f s: %+.1f %%)\n",
              100 * f_under, 100 * crest, t_crest, 100 * measured, t_measured, 100 * (crest / measured - 1));
  EXPECT_GT(f_under, 0.6) << "the slide must enter the water";
  EXPECT_NEAR(crest, measured, 0.15 * measured) << "wg1's leading crest";
  EXPECT_NEAR(t_crest, t_measured, 0.1) << "when the crest passes wg1";
}

}  // namespace
}  // namespace geosph
