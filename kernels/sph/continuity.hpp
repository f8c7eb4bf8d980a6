// Continuity equation, seed 000: d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij.
#pragma once
#include "core/vec.hpp"

namespace geosph {

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Real continuity_term(Real m_j, const Vec<D>& v_ij,
                                                 const Vec<D>& gradW) {
  return m_j * dot(v_ij, gradW);
}

}  // namespace geosph
