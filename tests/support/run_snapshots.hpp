// Calls f(snapshot) for a run folder's particles_NNNNNN.h5 from number `first` on, in order, until
// the first one missing (the regression tests' per-snapshot measurements).
#pragma once
#include <cstdio>
#include <string>

#include "io/snapshot.hpp"

namespace geosph {

template <class F>
void for_each_run_snapshot(const std::string& dir, int first, F&& f) {
  for (int k = first;; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/particles_%06d.h5", k);
    SnapshotData s;
    try {
      s = read_snapshot(dir + name);
    } catch (const std::exception&) {
      return;
    }
    f(s);
  }
}

}  // namespace geosph
