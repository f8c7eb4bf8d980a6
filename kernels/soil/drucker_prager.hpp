// Drucker-Prager plasticity after Bui, Fukagawa, Sako & Ohno (2008), seed 000 "Model for Soil":
//   yield     f = sqrt(J2) + alpha_phi I1 - k_c      (compression negative)
//   potential g = sqrt(J2) + alpha_psi I1
// Constants from cohesion c, friction angle phi and dilatancy angle psi:
//   plane strain (seed 000, 2D): alpha = tan(phi) / sqrt(9 + 12 tan^2 phi), k_c = 3 c / sqrt(...)
//   3D cones fitted to Mohr-Coulomb: compression (outer), extension, inscribed (inner).
// Stress return after every update (Bui et al. 2008, Sec. 3.3):
//   1. tension cracking: if -alpha_phi I1 + k_c < 0, shift the mean stress to the apex,
//      sigma_ii -= (I1 - k_c / alpha_phi) / 3;
//   2. scaling: if -alpha_phi I1 + k_c < sqrt(J2), scale the deviator by
//      r = (-alpha_phi I1 + k_c) / sqrt(J2), which puts the state on the yield surface.
// Status: these functions and their unit tests exist; the soil solver (stress rate, momentum with
// stress, walls for soil) is issue 3's work and does not call them yet.
#pragma once
#include <cmath>
#include <type_traits>

#include "core/compat.hpp"
#include "soil/stress.hpp"

namespace geosph {

enum class DruckerPragerFit : int {
  PlaneStrain = 0,
  Compression = 1,
  Extension = 2,
  Inscribed = 3
};

struct DruckerPrager {
  Real alpha_phi, k_c, alpha_psi;

  // Host: constants from c (Pa), phi and psi (radians).
  static DruckerPrager make(double c, double phi, double psi, DruckerPragerFit fit) {
    auto fitted = [fit](double angle, double coh, double& alpha, double& k) {
      const double s = std::sin(angle), t = std::tan(angle), co = std::cos(angle),
                   r3 = std::sqrt(3.0);
      switch (fit) {
        case DruckerPragerFit::PlaneStrain: {
          const double d = std::sqrt(9 + 12 * t * t);
          alpha = t / d;
          k = 3 * coh / d;
          break;
        }
        case DruckerPragerFit::Compression:
          alpha = 2 * s / (r3 * (3 - s));
          k = 6 * coh * co / (r3 * (3 - s));
          break;
        case DruckerPragerFit::Extension:
          alpha = 2 * s / (r3 * (3 + s));
          k = 6 * coh * co / (r3 * (3 + s));
          break;
        case DruckerPragerFit::Inscribed: {
          const double d = std::sqrt(3 + s * s);
          alpha = s / (r3 * d);
          k = r3 * coh * co / d;
          break;
        }
      }
    };
    double ap, kc, aps, unused;
    fitted(phi, c, ap, kc);
    fitted(psi, 0.0, aps, unused);
    return {Real(ap), Real(kc), Real(aps)};
  }

  KOKKOS_INLINE_FUNCTION Real yield(const SymTensor& s) const {
    return math::sqrt(s.J2()) + alpha_phi * s.trace() - k_c;
  }

  // Returns the stress brought back onto (or inside) the yield surface; elastic states unchanged.
  KOKKOS_INLINE_FUNCTION SymTensor return_to_yield(SymTensor s) const {
    Real I1 = s.trace();
    if (-alpha_phi * I1 + k_c < Real(0)) {  // 1. tension cracking: to the apex
      const Real shift = (I1 - k_c / alpha_phi) / Real(3);
      s.xx -= shift;
      s.yy -= shift;
      s.zz -= shift;
      I1 = s.trace();
    }
    const Real q = math::sqrt(s.J2());
    const Real room = -alpha_phi * I1 + k_c;  // sqrt(J2) allowed at this I1
    if (q > room) {                           // 2. scale the deviator onto the surface
      const Real r = room > Real(0) ? room / q : Real(0);
      const Real m = I1 / Real(3);
      s.xx = m + r * (s.xx - m);
      s.yy = m + r * (s.yy - m);
      s.zz = m + r * (s.zz - m);
      s.xy *= r;
      s.xz *= r;
      s.yz *= r;
    }
    return s;
  }
};

static_assert(std::is_trivially_copyable<DruckerPrager>::value, "device struct must be POD");

}  // namespace geosph
