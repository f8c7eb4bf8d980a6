// The debug check of the passes' declared write sets (sim/passes.hpp): with GEOSPH_CHECK_PASSES
// (the debug presets), run_pass hashes every field outside the pass's write set before and after
// it and throws PassDeclarationError naming the pass and the first field that changed. Elsewhere
// run_pass only runs the pass. Host mirrors: a debug build's price, never a release build's.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/particles.hpp"
#include "dem/grains.hpp"
#include "sim/passes.hpp"

namespace geosph {

#ifdef GEOSPH_CHECK_PASSES
inline constexpr bool pass_check_enabled = true;
#else
inline constexpr bool pass_check_enabled = false;
#endif

// A pass changed a field it does not declare it writes.
struct PassDeclarationError : std::logic_error {
  using std::logic_error::logic_error;
};

namespace pass_check {

struct Hashes {
  int n = 0;
  std::vector<const char*> label;
  std::vector<std::uint64_t> hash;
};

template <std::size_t N>
int bit_of(const char* label, const char* const (&labels)[N]) {
  for (std::size_t k = 0; k < N; ++k)
    if (std::strcmp(label, labels[k]) == 0) return int(k);
  throw PassDeclarationError(std::string("field ") + label + " has no bit in sim/passes.hpp");
}

// FNV-1a over the bits of the first n rows of each field outside `writes`.
template <class Store, std::size_t N>
Hashes hash_fields(const Store& S, int n, const char* const (&labels)[N], FieldMask writes) {
  Hashes h;
  h.n = n;
  S.for_each_field([&](const char* label, const auto& view, FieldIo) {
    if (writes & (FieldMask(1) << bit_of(label, labels))) return;
    const auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    using V = std::decay_t<decltype(m)>;
    std::uint64_t x = 1469598103934665603ull;
    auto mix = [&x](const auto& value) {
      unsigned char b[sizeof(value)];
      std::memcpy(b, &value, sizeof(value));
      for (unsigned char c : b) x = (x ^ c) * 1099511628211ull;
    };
    const int rows = std::min<int>(n, int(m.extent(0)));
    for (int i = 0; i < rows; ++i) {
      if constexpr (int(V::rank) == 1)
        mix(m(i));
      else
        for (std::size_t k = 0; k < m.extent(1); ++k) mix(m(i, k));
    }
    h.label.push_back(label);
    h.hash.push_back(x);
  });
  return h;
}

inline void expect_unchanged(const Pass& pass, const Hashes& before, const Hashes& after) {
  if (before.n != after.n && pass.writes != pf::all)
    throw PassDeclarationError(std::string("pass ") + pass.name + " changed the particle count");
  for (std::size_t k = 0; k < before.hash.size(); ++k)
    if (k >= after.hash.size() || before.hash[k] != after.hash[k])
      throw PassDeclarationError(std::string("pass ") + pass.name + " wrote " + before.label[k] +
                                 ", which it does not declare (sim/passes.hpp)");
}

}  // namespace pass_check

// Runs one pass of the step; under GEOSPH_CHECK_PASSES checks its write sets.
template <int D, class F>
void run_pass(const Pass& pass, const Particles<D>& P, const Grains<D>& G, F&& run) {
  if constexpr (!pass_check_enabled) {
    run();
  } else {
    using namespace pass_check;
    const Hashes p0 = hash_fields(P, P.n, particle_field_labels, pass.writes);
    const Hashes g0 = hash_fields(G, G.n, grain_field_labels, pass.grain_writes);
    run();
    expect_unchanged(pass, p0, hash_fields(P, P.n, particle_field_labels, pass.writes));
    expect_unchanged(pass, g0, hash_fields(G, G.n, grain_field_labels, pass.grain_writes));
  }
}

}  // namespace geosph
