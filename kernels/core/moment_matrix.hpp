// Inverse of the kernel moment matrix M_ab = sum_j V_j (x_j - x_i)_a d_b W_ij (Bonet & Lok 1999),
// which makes an SPH gradient exact for linear fields wherever M is invertible. Used by the soil
// velocity gradient and the coupling's pore-pressure gradient at a carrier.
#pragma once
#include "core/compat.hpp"
#include "core/real.hpp"

namespace geosph {

// False (Minv untouched) when M is near singular -- a particle with too few neighbours to span the
// space -- so the caller falls back to the uncorrected gradient.
template <int D>
KOKKOS_INLINE_FUNCTION bool invert_moment_matrix(const Real (&M)[D][D], Real (&Minv)[D][D]) {
  Real tr = 0;
  for (int a = 0; a < D; ++a) tr += M[a][a];
  if (!(tr > Real(0))) return false;
  const Real scale = tr / Real(D);  // ~1 for a full support
  if constexpr (D == 2) {
    const Real det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    if (!(det > Real(0.05) * scale * scale)) return false;
    const Real id = Real(1) / det;
    Minv[0][0] = M[1][1] * id;
    Minv[0][1] = -M[0][1] * id;
    Minv[1][0] = -M[1][0] * id;
    Minv[1][1] = M[0][0] * id;
  } else {
    Real C[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int a1 = (a + 1) % 3, a2 = (a + 2) % 3, b1 = (b + 1) % 3, b2 = (b + 2) % 3;
        C[a][b] = M[a1][b1] * M[a2][b2] - M[a1][b2] * M[a2][b1];  // cofactor
      }
    const Real det = M[0][0] * C[0][0] + M[0][1] * C[0][1] + M[0][2] * C[0][2];
    if (!(det > Real(0.05) * scale * scale * scale)) return false;
    const Real id = Real(1) / det;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) Minv[a][b] = C[b][a] * id;
  }
  return true;
}

}  // namespace geosph
