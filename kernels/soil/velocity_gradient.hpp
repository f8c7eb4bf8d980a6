// SPH velocity gradient of seed 000 (Bui et al. 2008), with the optional kernel-gradient
// correction of Bonet & Lok (1999):
//   G_ab = sum_j V_j (v_j - v_i)_a d_b W_ij,   M_ab = sum_j V_j (x_j - x_i)_a d_b W_ij,
//   standard:  L = G         (exact for linear fields only where M = I: a full, regular support)
//   corrected: L = G M^-1    (exact for linear fields wherever M is invertible: also at free
//                             surfaces and walls, and with any kernel or h/dp)
// Both sums come from the same neighbour loop, so the correction costs no extra pass.
// L_ab = d v_a / d x_b; plane strain leaves row and column 2 zero.
#pragma once
#include "core/compat.hpp"
#include "core/moment_matrix.hpp"
#include "core/vec.hpp"
#include "soil/jaumann_stress_rate.hpp"

namespace geosph {

template <int D>
struct VelocityGradientSum {
  Real G[D][D];
  Real M[D][D];

  KOKKOS_INLINE_FUNCTION static VelocityGradientSum zero() {
    VelocityGradientSum s;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) s.G[a][b] = s.M[a][b] = Real(0);
    return s;
  }

  // One neighbour: V_j its volume, v_ji = v_j - v_i, r_ij = x_i - x_j.
  KOKKOS_FORCEINLINE_FUNCTION void add(Real V_j, const Vec<D>& v_ji, const Vec<D>& r_ij,
                                       const Vec<D>& gradW) {
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        G[a][b] += V_j * v_ji[a] * gradW[b];
        M[a][b] -= V_j * r_ij[a] * gradW[b];
      }
  }

  // The same neighbour's terms in 2D, for a sum kept elsewhere (a SIMD row's lanes): G_xx, G_xy,
  // G_yx, G_yy, then M_xx, M_yy, M_xy (M is symmetric: gradW is along r_ij).
  struct Terms2D {
    Real t[7];
  };
  // (vectors by value: a reference into a SIMD loop's lane kept it from vectorising)
  KOKKOS_FORCEINLINE_FUNCTION static Terms2D terms_2d(Real V_j, Vec<D> v_ji, Vec<D> r_ij,
                                                      Vec<D> gradW) {
    static_assert(D == 2, "2D terms");
    const Real vx = V_j * v_ji[0], vy = V_j * v_ji[1], rx = V_j * r_ij[0], ry = V_j * r_ij[1];
    return {{vx * gradW[0], vx * gradW[1], vy * gradW[0], vy * gradW[1], -rx * gradW[0],
             -ry * gradW[1], -rx * gradW[1]}};
  }

  // Adds the sums of terms_2d's terms.
  KOKKOS_FORCEINLINE_FUNCTION void add_terms_2d(const Real* t) {
    static_assert(D == 2, "2D terms");
    G[0][0] += t[0];
    G[0][1] += t[1];
    G[1][0] += t[2];
    G[1][1] += t[3];
    M[0][0] += t[4];
    M[1][1] += t[5];
    M[0][1] += t[6];
    M[1][0] += t[6];
  }

  // L = G M^-1 (corrected) or G; a near-singular M (a particle with too few neighbours to span
  // the space) falls back to the standard form.
  KOKKOS_INLINE_FUNCTION VelocityGradient gradient(bool corrected) const {
    Real Minv[D][D] = {};
    bool use = corrected;
    if (use) use = invert(Minv);
    VelocityGradient out;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out.L[a][b] = Real(0);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        if (!use) {
          out.L[a][b] = G[a][b];
          continue;
        }
        Real t = 0;
        for (int c = 0; c < D; ++c) t += G[a][c] * Minv[c][b];
        out.L[a][b] = t;
      }
    return out;
  }

  KOKKOS_INLINE_FUNCTION bool invert(Real (&Minv)[D][D]) const {
    return invert_moment_matrix<D>(M, Minv);
  }
};

}  // namespace geosph
