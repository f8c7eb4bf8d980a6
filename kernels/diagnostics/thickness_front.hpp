// The front of a deposit at a thickness: the one definition the `front` probe (on device,
// diagnostics/probes.cpp) and the soil report (on the host, from a snapshot) share.
//  - Thickness: each soil particle's volume m / rho goes to the two nodes nearest it with linear
//    weights (nodes at integer multiples of delta = window / nodes_per_window, the same for every
//    caller); at node n the thickness is sum_m B_m (1 - |m - n| / K) / (window x across),
//    K = nodes_per_window: the volume averaged with triangular weights that vanish at +-window
//    (a window-wide box average applied twice; half-height width = window), per unit of floor;
//    between nodes, linearly interpolated.
//  - Front: with a the furthest soil particle where that thickness is at least the threshold and
//    b the next soil particle beyond it, the point between them where the thickness, interpolated
//    linearly from a to b, reaches the threshold (a itself when no particle lies beyond). It moves
//    continuously with the particles, where a front counted in whole particles jumps by a row when
//    the threshold is one row thick, and it never lies beyond the soil, where the average of an
//    abrupt edge would reach up to a window past it.
#pragma once
#include <Kokkos_Core.hpp>

namespace geosph {
namespace thickness_front {

constexpr int nodes_per_window = 8;

// Share of a particle at x that goes to the node at node_x (nodes delta apart).
KOKKOS_INLINE_FUNCTION double node_share(double x, double node_x, double delta) {
  const double d = (x > node_x ? x - node_x : node_x - x) / delta;
  return d < 1 ? 1 - d : 0;
}

// Thickness x window x across at node k of B[0..count): sum_m B_m (1 - |m - k| / K).
KOKKOS_INLINE_FUNCTION double node_thickness(const double* B, long count, long k) {
  double t = 0;
  for (long m = k - nodes_per_window + 1; m < k + nodes_per_window; ++m)
    if (m >= 0 && m < count) t += B[m] * (1 - double(m > k ? m - k : k - m) / nodes_per_window);
  return t;
}

// The node values T[0..count) (nodes at (first + k) delta) interpolated at x; 0 beyond them.
KOKKOS_INLINE_FUNCTION double at(const double* T, long first, long count, double delta, double x) {
  const double u = x / delta - double(first);
  const long k = u >= 0 ? long(u) : -long(-u) - 1;  // floor(u)
  const double f = u - double(k);
  const double lo = (k >= 0 && k < count) ? T[k] : 0,
               hi = (k + 1 >= 0 && k + 1 < count) ? T[k + 1] : 0;
  return lo + f * (hi - lo);
}

// The front between a (at xa, ta >= need) and b (at xb, tb < need; xb = xa when none).
KOKKOS_INLINE_FUNCTION double between(double xa, double ta, double xb, double tb, double need) {
  return ta > tb ? xa + (xb - xa) * (ta - need) / (ta - tb) : xa;
}

}  // namespace thickness_front
}  // namespace geosph
