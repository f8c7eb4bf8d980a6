// Grain test cases written from TOML text: a case file in the test output folder, loaded like a
// user's. Host-side accessors read one grain back after each step.
#pragma once
#include <Kokkos_Core.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "case/case.hpp"
#include "sim/system.hpp"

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

// Reads grains back each step through host mirrors made once (tests step thousands of times;
// a mirror allocated per read made the sanitizer build crawl).
template <int D>
class GrainReader {
 public:
  explicit GrainReader(System<D>& sim)
      : sim_(sim),
        x_(Kokkos::create_mirror_view(sim.grains().x)),
        v_(Kokkos::create_mirror_view(sim.grains().v)),
        w_(Kokkos::create_mirror_view(sim.grains().w)),
        f_(Kokkos::create_mirror_view(sim.grains().f)) {}
  GrainState operator()(int i) {
    const Grains<D>& G = sim_.grains();
    Kokkos::deep_copy(x_, G.x);
    Kokkos::deep_copy(v_, G.v);
    Kokkos::deep_copy(w_, G.w);
    Kokkos::deep_copy(f_, G.f);
    GrainState s;
    for (int a = 0; a < D; ++a) {
      s.x[a] = x_(i, a);
      s.v[a] = v_(i, a);
      s.f[a] = f_(i, a);
    }
    if (D == 3) for (int a = 0; a < 3; ++a) s.w[a] = w_(i, a);
    else s.w[2] = w_(i, 0);
    return s;
  }

 private:
  System<D>& sim_;
  typename Kokkos::View<Real* [D]>::HostMirror x_;
  typename Kokkos::View<Real* [D]>::HostMirror v_;
  typename Kokkos::View<Real* [Grains<D>::W]>::HostMirror w_;
  typename Kokkos::View<Real* [D]>::HostMirror f_;
};

}  // namespace geosph
