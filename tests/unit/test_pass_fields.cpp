// The passes' declared write sets (sim/passes.hpp) against what they write: in a build with
// GEOSPH_CHECK_PASSES (the debug presets) every pass of the step hashes the fields outside its
// write set before and after it and throws naming the field that changed. Every shipped case
// takes its set-up and first two steps under that check (the landslide flumes at 8 mm); and a pass declared without a field it
// writes is caught (the check itself can fail).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "sim/system.hpp"

namespace geosph {
namespace {

std::vector<std::string> shipped_cases() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(GEOSPH_SOURCE_DIR) + "/cases"))
    if (e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

template <int D>
void first_steps(const Case& c, int steps) {
  System<D> sim(c);
  sim.initialise();
  for (int k = 0; k < steps; ++k) sim.advance(sim.next_dt());
}

TEST(PassFields, EveryShippedCaseWritesOnlyWhatItsPassesDeclare) {
  if (!pass_check_enabled) GTEST_SKIP() << "the check is compiled with GEOSPH_CHECK_PASSES (the debug presets)";
  const std::vector<std::string> cases = shipped_cases();
  ASSERT_GE(cases.size(), 25u);
  for (const std::string& path : cases) {
    SCOPED_TRACE(path);
    // the flumes at 8 mm (their default 2 mm takes most of the time, the same passes at 16x the
    // particles and hashes)
    const bool flume = path.find("landslide_wave_case") != std::string::npos;
    const Case c = load_case(path, flume ? std::vector<std::string>{"dp=0.008"} : std::vector<std::string>{});
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (c.dimension == 2) first_steps<2>(c, 2);
      else first_steps<3>(c, 2);
    } catch (const PassDeclarationError& e) {
      ADD_FAILURE() << path << ": " << e.what();
    }
    std::printf("%s: %.1f s\n", path.c_str() + std::string(GEOSPH_SOURCE_DIR).size() + 1,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

void write_density(const Particles<2>& P) { Kokkos::deep_copy(P.rho, Real(1234)); }

TEST(PassFields, AnUndeclaredWriteIsCaught) {
  if (!pass_check_enabled) GTEST_SKIP() << "the check is compiled with GEOSPH_CHECK_PASSES (the debug presets)";
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_2d.toml", {});
  System<2> sim(c);
  Particles<2>& P = sim.particle_views();
  const Pass lying{"writes rho, declares p", pf::rho, pf::p};
  try {
    run_pass(lying, P, sim.grains(), [&] { write_density(P); });
    FAIL() << "the undeclared write of rho was not caught";
  } catch (const PassDeclarationError& e) {
    EXPECT_NE(std::string(e.what()).find("geosph::rho"), std::string::npos) << e.what();
  }
  const Pass honest{"writes rho", pf::rho, pf::rho};
  EXPECT_NO_THROW(run_pass(honest, P, sim.grains(), [&] { write_density(P); }));
}

}  // namespace
}  // namespace geosph
