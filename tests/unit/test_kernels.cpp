// Smoothing kernels on a lattice (away from boundaries) against the exact identities of
// VALIDATION.md: sum_j V_j W_ij = 1 and sum_j V_j (x_j - x_i) (x) grad_i W_ij = I, with
// grad_i W_ij the gradient of W(x_i - x_j) with respect to x_i; and the Tait EOS round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/smoothing_kernel.hpp"
#include "sph/tait_eos.hpp"

namespace geosph {
namespace {

// Lattice sums around the origin at spacing dp = 1, h = ratio: returns the kernel integral and
// the tensor M_ab = sum_j V_j (x_j - x_i)_a (grad_i W_ij)_b with x_i at the origin.
template <int D>
void lattice_sums(KernelType type, double ratio, double offset, double& integral, double M[3][3]) {
  const SmoothingKernel<D> k = SmoothingKernel<D>::make(type, Real(ratio));
  const int R = int(std::ceil(2 * ratio)) + 1;
  integral = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) M[a][b] = 0;
  const int kz = D == 3 ? R : 0;
  for (int i = -R; i <= R; ++i)
    for (int j = -R; j <= R; ++j)
      for (int l = -kz; l <= kz; ++l) {
        double xj[3] = {i + offset, j + 0.5 * offset, D == 3 ? l - 0.3 * offset : 0.0};
        double r = 0;
        for (int a = 0; a < D; ++a) r += xj[a] * xj[a];
        r = std::sqrt(r);
        integral += k.W(Real(r));
        // grad_i W_ij = (x_i - x_j) F(r), x_i = 0
        const double F = k.dWdr_over_r(Real(r));
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) M[a][b] += xj[a] * (-xj[b]) * F;  // (x_j - x_i)_a (grad_i W)_b
      }
}

// Lattice sums are exact only in the limit h/dp -> infinity; at the h/dp SPH runs use they are
// within a few per cent, and the error must fall as h/dp grows. Tolerances (measured, with a
// margin): 3.5 % at h/dp = 1.3, 0.5 % at 2, 0.1 % at 3.
template <int D>
void check_kernel(KernelType type) {
  const double ratios[] = {1.3, 2.0, 3.0}, tolerance[] = {0.035, 0.005, 0.001};
  for (int k = 0; k < 3; ++k)
    for (double offset : {0.0, 0.37}) {
      double integral, M[3][3];
      lattice_sums<D>(type, ratios[k], offset, integral, M);
      std::printf("%dD %s h/dp = %.1f offset %.2f: integral - 1 = %+.2e, M_00 - 1 = %+.2e\n", D,
                  type == KernelType::WendlandC2 ? "Wendland" : "cubic", ratios[k], offset,
                  integral - 1, M[0][0] - 1);
      EXPECT_NEAR(integral, 1.0, tolerance[k]) << "kernel integral, h/dp = " << ratios[k];
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b)
          EXPECT_NEAR(M[a][b], a == b ? 1.0 : 0.0, tolerance[k])
              << "gradient moment " << a << b << ", h/dp = " << ratios[k];
    }
}

TEST(Kernels, WendlandUnitIntegralAndGradient2D) { check_kernel<2>(KernelType::WendlandC2); }
TEST(Kernels, WendlandUnitIntegralAndGradient3D) { check_kernel<3>(KernelType::WendlandC2); }
TEST(Kernels, CubicUnitIntegralAndGradient2D) { check_kernel<2>(KernelType::CubicSpline); }
TEST(Kernels, CubicUnitIntegralAndGradient3D) { check_kernel<3>(KernelType::CubicSpline); }

// dW/dr from the closed form against a central difference of W.
TEST(Kernels, DerivativeMatchesFiniteDifference) {
  for (KernelType t : {KernelType::WendlandC2, KernelType::CubicSpline}) {
    const SmoothingKernel<3> k = SmoothingKernel<3>::make(t, Real(0.7));
    for (double r = 0.05; r < 1.4; r += 0.05) {
      // step and tolerance follow the precision (GEOSPH_REAL=float builds run this too)
      const bool dbl = sizeof(Real) == 8;
      const double e = dbl ? 1e-6 : 1e-2, tol = (dbl ? 1e-6 : 2e-3) * std::fabs(k.W(Real(0)));
      const double fd = (k.W(Real(r + e)) - k.W(Real(r - e))) / (2 * e);
      EXPECT_NEAR(k.dWdr_over_r(Real(r)) * r, fd, tol) << r;
    }
    EXPECT_EQ(k.W(Real(1.4)), Real(0));
  }
}

TEST(Kernels, TaitRoundTrip) {
  for (int gi : {7, 0}) {
    const double rho0 = 1000, c0 = 20, gamma = gi ? 7.0 : 1.4;
    const FluidMaterial f{Real(rho0), Real(c0), Real(gamma), Real(c0 * c0 * rho0 / gamma), gi};
    for (double p : {-1e4, 0.0, 1.0, 1e3, 5e4}) {
      const double rho = tait_density(f, Real(p));
      // rounding of rho is amplified by dp/drho / (rho0 / rho) ~ gamma B: tolerance in machine epsilons
      const double eps = std::numeric_limits<Real>::epsilon();
      EXPECT_NEAR(tait_pressure(f, Real(rho)), p, 20 * eps * (gamma * double(f.B) + std::fabs(p)))
          << "gamma " << gamma;
    }
    const double eps = std::numeric_limits<Real>::epsilon();
    EXPECT_NEAR(tait_pressure(f, Real(1.01 * rho0)),
                c0 * c0 * rho0 / gamma * (std::pow(1.01, gamma) - 1), 20 * eps * gamma * double(f.B));
  }
}

}  // namespace
}  // namespace geosph
