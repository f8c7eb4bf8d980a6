// Symmetric stress tensor of a soil particle (compression negative). In 2D plane strain the
// components xx, yy, xy and zz are used (I1 and J2 need zz); xz = yz = 0.
#pragma once
#include <type_traits>

#include "core/compat.hpp"
#include "core/real.hpp"
#include "core/vec.hpp"

namespace geosph {

struct SymTensor {
  Real xx, yy, zz, xy, xz, yz;

  KOKKOS_FORCEINLINE_FUNCTION static SymTensor zero() { return {0, 0, 0, 0, 0, 0}; }
  KOKKOS_FORCEINLINE_FUNCTION Real trace() const { return xx + yy + zz; }  // I1
  KOKKOS_FORCEINLINE_FUNCTION SymTensor deviator() const {
    const Real m = trace() / Real(3);
    return {xx - m, yy - m, zz - m, xy, xz, yz};
  }
  // J2 = s:s / 2
  KOKKOS_FORCEINLINE_FUNCTION Real J2() const {
    const SymTensor s = deviator();
    return Real(0.5) * (s.xx * s.xx + s.yy * s.yy + s.zz * s.zz) + s.xy * s.xy + s.xz * s.xz +
           s.yz * s.yz;
  }
  KOKKOS_FORCEINLINE_FUNCTION Real component(int a, int b) const {
    if (a == b) return a == 0 ? xx : (a == 1 ? yy : zz);
    const int k = a + b;  // 1: xy, 2: xz, 3: yz
    return k == 1 ? xy : (k == 2 ? xz : yz);
  }
};

// sigma . g for a D-vector g (the in-plane rows of sigma in 2D).
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> apply(const SymTensor& s, const Vec<D>& g) {
  Vec<D> r;
  for (int a = 0; a < D; ++a) {
    Real t = 0;
    for (int b = 0; b < D; ++b) t += s.component(a, b) * g[b];
    r[a] = t;
  }
  return r;
}

KOKKOS_FORCEINLINE_FUNCTION SymTensor operator+(const SymTensor& a, const SymTensor& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
KOKKOS_FORCEINLINE_FUNCTION SymTensor operator*(Real k, const SymTensor& a) {
  return {k * a.xx, k * a.yy, k * a.zz, k * a.xy, k * a.xz, k * a.yz};
}

// Row i of a View<Real*[6]> as a tensor, and back.
template <class V>
KOKKOS_FORCEINLINE_FUNCTION SymTensor load_tensor(const V& v, int i) {
  return {v(i, 0), v(i, 1), v(i, 2), v(i, 3), v(i, 4), v(i, 5)};
}
template <class V>
KOKKOS_FORCEINLINE_FUNCTION void store_tensor(const V& v, int i, const SymTensor& s) {
  v(i, 0) = s.xx;
  v(i, 1) = s.yy;
  v(i, 2) = s.zz;
  v(i, 3) = s.xy;
  v(i, 4) = s.xz;
  v(i, 5) = s.yz;
}

static_assert(std::is_trivially_copyable<SymTensor>::value, "device struct must be POD");

}  // namespace geosph
