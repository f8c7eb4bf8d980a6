// End-of-run report for soil cases (host side, from the final snapshot):
//  - the free-surface profile of the soil, one row per column of width dp: profile.csv, with the
//    deposit's thickness there (soil volume per unit floor length, per unit depth: sum m / rho
//    over the column / dp; in 3D also divided by the soil's initial extent across the flow);
//  - the deposit front at thicknesses of 1, 5 and 10 % of the soil's initial height H0: where
//    the thickness, averaged along x (axis 0) over H0 / 10, falls through that for the last time
//    within the soil (diagnostics/thickness_front.hpp, the `front` probe's measure).
//    A front measured in metres converges with dp; the largest x of particles whose kernel is
//    well filled (the `front` probe with min_fill) is a thickness of about two particle rows,
//    so on a deposit that ends in a thin tail it moves out as dp shrinks (docs/validation/soil.md);
//  - the failure-surface angle: the boundary of the soil that has not moved (displacement below
//    2 % of H0: a length, not a fraction of dp, so the angle converges with dp; with dp / 2 the
//    first failure read 64 / 53 / 47 deg at L/dp = 20 / 40 / 80, with 2 % of H0 51 / 50 / 50),
//    traced row by row in the reference configuration from the back (low x) side
//    and fitted with a line; its angle from the horizontal is, at first failure, the shear band's
//    (Arthur et al. 1977: 45 + (phi + psi) / 4 in plane strain, between the Roscoe 45 + psi / 2
//    and the Coulomb / Rankine 45 + phi / 2).
#pragma once
#include <string>

#include "case/case.hpp"
#include "io/snapshot.hpp"

namespace geosph {

struct SoilReport {
  std::string profile_csv;  // x, surface, particles
  bool has_failure_surface = false;
  double failure_angle_deg = 0;  // from the horizontal
  int rows = 0;                  // rows in the fit
  double initial_height = 0;     // H0: the soil's initial extent along the vertical (up) axis
  // deposit front at thickness fractions deposit_fractions[k] of H0; -1 where the deposit is
  // nowhere that thick
  static constexpr int fronts = 3;
  static constexpr double deposit_fractions[fronts] = {0.01, 0.05, 0.10};
  static constexpr const char* deposit_names[fronts] = {"deposit_front_1pct", "deposit_front_5pct",
                                                        "deposit_front_10pct"};
  double deposit_front[fronts] = {-1, -1, -1};
  std::string message;  // one line for the console
};

SoilReport soil_report(const Case& c, const SnapshotData& s);

}  // namespace geosph
