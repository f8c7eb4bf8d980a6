// Interphase momentum-exchange coefficient beta (kg m^-3 s^-1, per unit mixture volume): the drag
// per unit volume on the water is -beta (u - v), on the soil +beta (u - v), with u the water's and
// v the soil's velocity (interstitial). Inputs: porosity n, slip speed w = |u - v|, the water's
// dynamic viscosity mu and density rho, the grain diameter d, the intrinsic permeability k.
// Reynolds number: Re = rho n w d / mu, on the superficial slip velocity n w.
//   darcy          beta = n^2 mu / k                       (q = n w = k / mu (-dp/dx) at rest)
//   kozeny_carman  beta = 150 (1 - n)^2 mu / (n d^2)       (Darcy with Carman's k = n^3 d^2 / (150
//   (1-n)^2);
//                                                          150, not 180, so it is Ergun's viscous
//                                                          limit)
//   ergun          Ergun (1952) for n <= 0.8, Wen & Yu (1966) above, blended smoothly by
//                  phi = 1/2 + atan(262.5 (n - 0.8)) / pi (Huilin & Gidaspow 2003):
//                    Ergun  beta = 150 (1 - n)^2 mu / (n d^2) + 1.75 (1 - n) rho w / d
//                    Wen-Yu beta = 3/4 C_d (1 - n) n rho w n^-2.65 / d,
//                           C_d = 24 / Re (1 + 0.15 Re^0.687) (Re < 1000), 0.44 above
//   di_felice      Di Felice (1994): beta = 3/4 C_d (1 - n) n^2 rho w n^-chi / d,
//                    C_d = (0.63 + 4.8 / sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)
// Each is written so that w -> 0 stays finite (C_d w formed without dividing by Re).
#pragma once
#include "core/compat.hpp"
#include "core/real.hpp"

namespace geosph {

enum class DragModel : int { Darcy = 0, KozenyCarman = 1, Ergun = 2, DiFelice = 3 };

struct DragInputs {
  Real n;    // porosity
  Real w;    // slip speed |u - v|, m/s
  Real mu;   // water's dynamic viscosity, Pa s
  Real rho;  // water's density, kg/m^3
  Real d;    // grain diameter, m
  Real k;    // intrinsic permeability, m^2 (Darcy)
};

KOKKOS_INLINE_FUNCTION Real drag_ergun(const DragInputs& q) {
  const Real s = Real(1) - q.n;
  return Real(150) * s * s * q.mu / (q.n * q.d * q.d) + Real(1.75) * s * q.rho * q.w / q.d;
}

KOKKOS_INLINE_FUNCTION Real drag_wen_yu(const DragInputs& q) {
  const Real Re = q.rho * q.n * q.w * q.d / q.mu;
  // 3/4 C_d rho n w / d with C_d = 24 / Re (1 + 0.15 Re^0.687): 18 mu (1 + 0.15 Re^0.687) / d^2
  const Real cdw =
      Re < Real(1000)
          ? Real(18) * q.mu * (Real(1) + Real(0.15) * math::pow(Re, Real(0.687))) / (q.d * q.d)
          : Real(0.75) * Real(0.44) * q.rho * q.n * q.w / q.d;
  return cdw * (Real(1) - q.n) * math::pow(q.n, Real(-2.65));
}

KOKKOS_INLINE_FUNCTION Real drag_di_felice(const DragInputs& q) {
  const Real Re = q.rho * q.n * q.w * q.d / q.mu;
  // C_d w = (0.63 sqrt(w) + 4.8 sqrt(mu / (rho n d)))^2
  const Real a = Real(0.63) * math::sqrt(q.w) + Real(4.8) * math::sqrt(q.mu / (q.rho * q.n * q.d));
  const Real lg = math::log10(math::max(Re, Real(1e-12)));
  const Real chi =
      Real(3.7) - Real(0.65) * math::exp(Real(-0.5) * (Real(1.5) - lg) * (Real(1.5) - lg));
  return Real(0.75) * a * a * q.rho * (Real(1) - q.n) * q.n * q.n * math::pow(q.n, -chi) / q.d;
}

KOKKOS_INLINE_FUNCTION Real drag_coefficient(DragModel m, const DragInputs& q) {
  switch (m) {
    case DragModel::Darcy:
      return q.n * q.n * q.mu / q.k;
    case DragModel::KozenyCarman: {
      const Real s = Real(1) - q.n;
      return Real(150) * s * s * q.mu / (q.n * q.d * q.d);
    }
    case DragModel::Ergun: {
      const Real phi = Real(0.5) + math::atan(Real(262.5) * (q.n - Real(0.8))) / Real(math::pi);
      return (Real(1) - phi) * drag_ergun(q) + phi * drag_wen_yu(q);
    }
    default:
      return drag_di_felice(q);
  }
}

}  // namespace geosph
