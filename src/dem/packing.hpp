// Grains of the case's regions: a cubic lattice of spacing dp, or random non-overlapping
// insertion of a size distribution (random sequential addition; compact it with walls).
#pragma once
#include <vector>

#include "case/case.hpp"

namespace geosph {

struct GrainSeed {
  double x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  double r = 0;
  int mat = 0;
};

// Throws InputError naming the region when it cannot be filled as asked.
std::vector<GrainSeed> pack_grains(const Case& c);

}  // namespace geosph
