// Contact laws from the case: effective moduli of each material pair, damping ratios from the
// restitution coefficient, and the time step from the contact time. Host only.
#pragma once
#include <vector>

#include "case/case.hpp"
#include "dem/contact_law.hpp"

namespace geosph {

// Damping ratio beta for restitution e: ln e / sqrt(ln^2 e + pi^2) in magnitude (exact for the
// linear dashpot and for Hertz with the Tsuji dashpot, Antypov & Elliott 2011); with clipping
// (the force never pulls) the returned e is higher, so beta is found by integrating the contact
// in dimensionless form and bisecting until it returns e.
double damping_ratio(double e, bool hertz, bool clip);
// The restitution coefficient a damping ratio returns (the dimensionless contact integrated).
double restitution_of(double beta, bool hertz, bool clip);

// The law between grain materials p and q (or a wall of material q), from the case; with
// `preparation` its preparation_friction (where given) in place of friction.
ContactLaw make_contact_law(const Case& c, int p, int q, bool preparation = false);

// Shortest contact time scale over the materials: Rayleigh time pi R sqrt(rho/G) /
// (0.1631 nu + 0.8766) of the smallest grain of each material for Hertz, pi sqrt(m*/kn) for linear.
double critical_time(const Case& c, double rmin);

}  // namespace geosph
