// Three-component helpers for contact geometry: grains of both dimensions work in 3D vectors
// (z = 0 and rotation about z only in 2D), so one contact law serves disks and spheres.
#pragma once
#include "core/compat.hpp"
#include "core/vec.hpp"

namespace geosph {

using Vec3 = Vec<3>;

KOKKOS_INLINE_FUNCTION Vec3 vec3(Real x, Real y, Real z) {
  Vec3 r;
  r[0] = x;
  r[1] = y;
  r[2] = z;
  return r;
}
KOKKOS_INLINE_FUNCTION Vec3 cross(const Vec3& a, const Vec3& b) {
  return vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}
// Row i of a D-column View as a 3-vector (zero-padded), and back (the first D components).
template <int D, class V>
KOKKOS_INLINE_FUNCTION Vec3 load3(const V& view, int i, int offset = 0) {
  Vec3 r = Vec3::zero();
  for (int a = 0; a < D; ++a) r[a] = view(i, offset + a);
  return r;
}
template <int D, class V>
KOKKOS_INLINE_FUNCTION void store3(const V& view, int i, const Vec3& r, int offset = 0) {
  for (int a = 0; a < D; ++a) view(i, offset + a) = r[a];
}
// Angular quantities: 3 components in 3D, the z component alone in 2D.
template <int D, class V>
KOKKOS_INLINE_FUNCTION Vec3 load_spin(const V& view, int i, int offset = 0) {
  if (D == 3) return load3<3>(view, i, offset);
  return vec3(Real(0), Real(0), view(i, offset));
}
template <int D, class V>
KOKKOS_INLINE_FUNCTION void store_spin(const V& view, int i, const Vec3& r, int offset = 0) {
  if (D == 3)
    store3<3>(view, i, r, offset);
  else
    view(i, offset) = r[2];
}
// Keeps a history vector in the current tangent plane (normal n) without changing its length:
// a pair turning rigidly carries its spring along (tests/unit/test_dem_contact.cpp).
KOKKOS_INLINE_FUNCTION Vec3 rotate_into_plane(const Vec3& h, const Vec3& n) {
  const Real h2 = dot(h, h);
  if (h2 == Real(0)) return h;
  Vec3 p = h - dot(h, n) * n;
  const Real p2 = dot(p, p);
  if (p2 == Real(0)) return Vec3::zero();
  return math::sqrt(h2 / p2) * p;
}

}  // namespace geosph
