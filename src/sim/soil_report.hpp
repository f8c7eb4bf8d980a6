// End-of-run report for soil cases (host side, from the final snapshot):
//  - the free-surface profile of the soil, one row per column of width dp: profile.csv;
//  - the failure-surface angle: the boundary of the soil that has not moved (displacement below
//    half a spacing), traced row by row in the reference configuration from the back (low x) side
//    and fitted with a line; its angle from the horizontal is what the Rankine active wedge
//    predicts as 45 + phi / 2.
#pragma once
#include <string>

#include "case/case.hpp"
#include "io/snapshot.hpp"

namespace geosph {

struct SoilReport {
  std::string profile_csv;   // x, surface, particles
  bool has_failure_surface = false;
  double failure_angle_deg = 0;  // from the horizontal
  int rows = 0;                  // rows in the fit
  std::string message;           // one line for the console
};

SoilReport soil_report(const Case& c, const SnapshotData& s);

}  // namespace geosph
