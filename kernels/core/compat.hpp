// The one place that tests KOKKOS_VERSION: math functions, min/max and constants that moved
// between Kokkos 3.4 (Kokkos::Experimental::...) and 4.x (Kokkos::...).
#pragma once
#include <Kokkos_Core.hpp>

#if KOKKOS_VERSION >= 40000
#define GEOSPH_KOKKOS_MATH Kokkos
#else
#define GEOSPH_KOKKOS_MATH Kokkos::Experimental
#endif

// Forces a pair-law lambda to inline into the neighbour loop on host compilers (GCC otherwise
// keeps it out of line and the force loop runs ~1.5x slower); device compilers inline anyway.
#if defined(__GNUC__) && !defined(__CUDACC__) && !defined(__HIPCC__)
#define GEOSPH_INLINE_LAMBDA __attribute__((always_inline))
#else
#define GEOSPH_INLINE_LAMBDA
#endif

namespace geosph::math {

template <class T>
KOKKOS_INLINE_FUNCTION T sqrt(T x) {
  return GEOSPH_KOKKOS_MATH::sqrt(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T pow(T x, T y) {
  return GEOSPH_KOKKOS_MATH::pow(x, y);
}
template <class T>
KOKKOS_INLINE_FUNCTION T fabs(T x) {
  return GEOSPH_KOKKOS_MATH::fabs(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T floor(T x) {
  return GEOSPH_KOKKOS_MATH::floor(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T exp(T x) {
  return GEOSPH_KOKKOS_MATH::exp(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T log10(T x) {
  return GEOSPH_KOKKOS_MATH::log10(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T atan(T x) {
  return GEOSPH_KOKKOS_MATH::atan(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T sin(T x) {
  return GEOSPH_KOKKOS_MATH::sin(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T cos(T x) {
  return GEOSPH_KOKKOS_MATH::cos(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION bool isfinite(T x) {
  return GEOSPH_KOKKOS_MATH::isfinite(x);
}
template <class T>
KOKKOS_INLINE_FUNCTION T min(T a, T b) {
  return b < a ? b : a;
}
template <class T>
KOKKOS_INLINE_FUNCTION T max(T a, T b) {
  return a < b ? b : a;
}

constexpr double pi = 3.14159265358979323846;

}  // namespace geosph::math
