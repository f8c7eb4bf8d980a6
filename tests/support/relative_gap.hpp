// Comparing two evaluations of one field value by value.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace geosph {

// Largest |x - ref| over the values, relative to the largest |ref| (the absolute gap where ref is 0).
inline double relative_gap(const std::vector<double>& x, const std::vector<double>& ref) {
  double gap = 0, scale = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    gap = std::max(gap, std::fabs(x[k] - ref[k]));
    scale = std::max(scale, std::fabs(ref[k]));
  }
  return scale > 0 ? gap / scale : gap;
}

// Values that differ from ref (a NaN always does; relative_gap passes over NaN).
inline std::size_t mismatches(const std::vector<double>& x, const std::vector<double>& ref) {
  std::size_t n = x.size() == ref.size() ? 0 : std::max(x.size(), ref.size());
  for (std::size_t k = 0; k < std::min(x.size(), ref.size()); ++k) n += !(x[k] == ref[k]);
  return n;
}

}  // namespace geosph
