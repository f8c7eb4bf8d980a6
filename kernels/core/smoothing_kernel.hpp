// Smoothing kernels W(r, h) with support radius 2h, in 2D and 3D.
//  - cubic spline (Monaghan & Lattanzio 1985; seed 000's "weight function"),
//    sigma = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D;
//  - Wendland C2 (Wendland 1995; seed 003), W = sigma (1 - q/2)^4 (2q + 1), q = r/h in [0, 2],
//    sigma = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
// The choice is data (SmoothingKernel::type); the hot gathers are launched with it as a template
// argument (with_kernel_type), the other passes branch on it.
#pragma once
#include <type_traits>

#include "core/compat.hpp"
#include "core/real.hpp"

namespace geosph {

enum class KernelType : int { CubicSpline = 0, WendlandC2 = 1 };

template <int D>
struct SmoothingKernel {
  KernelType type = KernelType::WendlandC2;
  Real h = 1, inv_h = 1, sigma = 1;  // sigma already divided by h^D

  static SmoothingKernel make(KernelType t, Real h_) {
    SmoothingKernel k;
    k.type = t;
    k.h = h_;
    k.inv_h = Real(1) / h_;
    const double pi = math::pi;
    double s;
    if (t == KernelType::CubicSpline)
      s = (D == 2) ? 10.0 / (7.0 * pi) : 1.0 / pi;
    else
      s = (D == 2) ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
    double hd = 1;
    for (int a = 0; a < D; ++a) hd *= h_;
    k.sigma = Real(s / hd);
    return k;
  }

  KOKKOS_INLINE_FUNCTION Real support() const { return Real(2) * h; }

  // The kernel of type K (the hot gathers pick K when they are launched, with_kernel_type below:
  // a masked SIMD loop computes both sides of a runtime choice, the cubic spline's division
  // included, and the scalar loops are if-converted the same way).
  template <KernelType K>
  KOKKOS_FORCEINLINE_FUNCTION Real W_as(Real r) const {
    const Real q = r * inv_h;
    Real v;
    if constexpr (K == KernelType::CubicSpline) {
      const Real t = Real(2) - q;
      v = q < Real(1) ? sigma * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q)
                      : sigma * Real(0.25) * t * t * t;
    } else {
      const Real t = Real(1) - Real(0.5) * q;
      const Real t2 = t * t;
      v = sigma * t2 * t2 * (Real(2) * q + Real(1));
    }
    return q >= Real(2) ? Real(0) : v;
  }

  // dW/dr divided by r, so that grad_i W_ij = (x_i - x_j) * dWdr_over_r(r); finite at r -> 0.
  // Selects, no early returns: the fluid's row loop vectorises through it.
  template <KernelType K>
  KOKKOS_FORCEINLINE_FUNCTION Real dWdr_over_r_as(Real r) const {
    const Real q = r * inv_h;
    const Real s = sigma * inv_h * inv_h;
    Real v;
    if constexpr (K == KernelType::CubicSpline) {
      const Real t = Real(2) - q;
      const Real outer =
          q > Real(0) ? s * Real(-0.75) * t * t / (q > Real(0) ? q : Real(1)) : Real(0);
      v = q < Real(1) ? s * (Real(-3) + Real(2.25) * q) : outer;
    } else {
      // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3
      const Real t = Real(1) - Real(0.5) * q;
      v = s * Real(-5) * t * t * t;
    }
    return q >= Real(2) ? Real(0) : v;
  }

  // The kernel of this->type.
  KOKKOS_FORCEINLINE_FUNCTION Real W(Real r) const {
    return type == KernelType::CubicSpline ? W_as<KernelType::CubicSpline>(r)
                                           : W_as<KernelType::WendlandC2>(r);
  }
  KOKKOS_FORCEINLINE_FUNCTION Real dWdr_over_r(Real r) const {
    return type == KernelType::CubicSpline ? dWdr_over_r_as<KernelType::CubicSpline>(r)
                                           : dWdr_over_r_as<KernelType::WendlandC2>(r);
  }
};

// dW/dr / r of kernel type K as a callable: the factor a neighbour loop computes for the pairs it
// buffers (CellGrid::for_each_neighbour_with).
template <int D, KernelType K>
struct KernelGradientFactor {
  SmoothingKernel<D> kernel;
  KOKKOS_FORCEINLINE_FUNCTION Real operator()(Real r) const {
    return kernel.template dWdr_over_r_as<K>(r);
  }
};

// Calls f(std::integral_constant<KernelType, t>{}) (host side, where a pass is launched).
template <class F>
decltype(auto) with_kernel_type(KernelType t, F&& f) {
  if (t == KernelType::CubicSpline)
    return f(std::integral_constant<KernelType, KernelType::CubicSpline>{});
  return f(std::integral_constant<KernelType, KernelType::WendlandC2>{});
}

}  // namespace geosph
