// Base of the grain reductions that sum an array of doubles (Kokkos array reduction: value_type
// double[], value_count entries): the identity and the join, written once.
#pragma once
#include <Kokkos_Core.hpp>

namespace geosph {

struct ArraySum {
  using value_type = double[];
  unsigned value_count;

  KOKKOS_INLINE_FUNCTION void init(double* s) const {
    for (unsigned k = 0; k < value_count; ++k) s[k] = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double* s, const volatile double* o) const {
    for (unsigned k = 0; k < value_count; ++k) s[k] += o[k];
  }
  KOKKOS_INLINE_FUNCTION void join(double* s, const double* o) const {
    for (unsigned k = 0; k < value_count; ++k) s[k] += o[k];
  }
};

}  // namespace geosph
