// Grain test cases written from TOML text: a case file in the test output folder, loaded like a
// user's. Host-side accessors read one grain back after each step.
#pragma once
#include <Kokkos_Core.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "dem/dem_simulation.hpp"

namespace geosph {

inline Case dem_case_from_text(const std::string& tag, const std::string& toml,
                               const std::vector<std::string>& sets = {}) {
  const std::string dir = std::string(GEOSPH_TEST_OUTPUT) + "/dem_cases";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + tag + ".toml";
  std::ofstream(path) << toml;
  return load_case(path, sets);
}

// One grain's state, on the host.
struct GrainState {
  double x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, w[3] = {0, 0, 0}, f[3] = {0, 0, 0};
};

template <int D>
GrainState grain_state(DemSimulation<D>& sim, int i) {
  Grains<D>& G = sim.grains();
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.v);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.w);
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G.f);
  GrainState s;
  for (int a = 0; a < D; ++a) {
    s.x[a] = x(i, a);
    s.v[a] = v(i, a);
    s.f[a] = f(i, a);
  }
  if (D == 3) for (int a = 0; a < 3; ++a) s.w[a] = w(i, a);
  else s.w[2] = w(i, 0);
  return s;
}

}  // namespace geosph
