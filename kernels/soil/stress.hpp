// Symmetric stress tensor of a soil particle (compression negative). In 2D plane strain the
// components xx, yy, xy and zz are used (I1 and J2 need zz); xz = yz = 0.
#pragma once
#include <type_traits>

#include "core/compat.hpp"
#include "core/real.hpp"

namespace geosph {

struct SymTensor {
  Real xx, yy, zz, xy, xz, yz;

  KOKKOS_INLINE_FUNCTION static SymTensor zero() { return {0, 0, 0, 0, 0, 0}; }
  KOKKOS_INLINE_FUNCTION Real trace() const { return xx + yy + zz; }  // I1
  KOKKOS_INLINE_FUNCTION SymTensor deviator() const {
    const Real m = trace() / Real(3);
    return {xx - m, yy - m, zz - m, xy, xz, yz};
  }
  // J2 = s:s / 2
  KOKKOS_INLINE_FUNCTION Real J2() const {
    const SymTensor s = deviator();
    return Real(0.5) * (s.xx * s.xx + s.yy * s.yy + s.zz * s.zz) + s.xy * s.xy + s.xz * s.xz +
           s.yz * s.yz;
  }
  KOKKOS_INLINE_FUNCTION Real component(int a, int b) const {
    if (a == b) return a == 0 ? xx : (a == 1 ? yy : zz);
    const int k = a + b;  // 1: xy, 2: xz, 3: yz
    return k == 1 ? xy : (k == 2 ? xz : yz);
  }
};

static_assert(std::is_trivially_copyable<SymTensor>::value, "device struct must be POD");

}  // namespace geosph
