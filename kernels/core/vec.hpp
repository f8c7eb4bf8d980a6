// Small fixed-size vector for device code; D is 2 (plane) or 3.
#pragma once
#include <Kokkos_Core.hpp>
#include <type_traits>

#include "core/real.hpp"

// Loops over the D components: unrolled before vectorisation, so a SIMD loop over pairs holds
// no inner loops.
// (not under nvcc or hipcc, whose front ends warn on GCC pragmas; device compilers unroll these
// anyway)
#if defined(__GNUC__) && !defined(__clang__) && !defined(__CUDACC__) && !defined(__HIPCC__)
#define GEOSPH_UNROLL _Pragma("GCC unroll 8")
#else
#define GEOSPH_UNROLL
#endif

namespace geosph {

template <int D>
struct Vec {
  Real c[D];

  KOKKOS_FORCEINLINE_FUNCTION static Vec zero() {
    Vec v;
    GEOSPH_UNROLL
    for (int a = 0; a < D; ++a) v.c[a] = Real(0);
    return v;
  }
  KOKKOS_FORCEINLINE_FUNCTION Real& operator[](int a) { return c[a]; }
  KOKKOS_FORCEINLINE_FUNCTION const Real& operator[](int a) const { return c[a]; }
  KOKKOS_FORCEINLINE_FUNCTION Vec& operator+=(const Vec& o) {
    GEOSPH_UNROLL
    for (int a = 0; a < D; ++a) c[a] += o.c[a];
    return *this;
  }
  KOKKOS_FORCEINLINE_FUNCTION Vec& operator-=(const Vec& o) {
    GEOSPH_UNROLL
    for (int a = 0; a < D; ++a) c[a] -= o.c[a];
    return *this;
  }
};

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  return a += b;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  return a -= b;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator-(const Vec<D>& a) {
  return Vec<D>::zero() - a;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator*(Real s, Vec<D> a) {
  GEOSPH_UNROLL
  for (int k = 0; k < D; ++k) a.c[k] *= s;
  return a;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator*(Vec<D> a, Real s) {
  return s * a;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Real dot(const Vec<D>& a, const Vec<D>& b) {
  Real s = 0;
  GEOSPH_UNROLL
  for (int k = 0; k < D; ++k) s += a.c[k] * b.c[k];
  return s;
}

static_assert(std::is_trivially_copyable<Vec<2>>::value, "Vec must be trivially copyable");
static_assert(std::is_trivially_copyable<Vec<3>>::value, "Vec must be trivially copyable");

// Row i of a View<Real*[D]> as a Vec, and back.
template <int D, class V>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> load(const V& view, int i) {
  Vec<D> r;
  GEOSPH_UNROLL
  for (int a = 0; a < D; ++a) r.c[a] = view(i, a);
  return r;
}
template <int D, class V>
KOKKOS_FORCEINLINE_FUNCTION void store(const V& view, int i, const Vec<D>& r) {
  GEOSPH_UNROLL
  for (int a = 0; a < D; ++a) view(i, a) = r.c[a];
}

}  // namespace geosph
