// Bit-for-bit comparison of two snapshots' state (every field a restart reads; the snapshot
// number is left out: a run that was interrupted has written one snapshot more).
#pragma once
#include <string>

#include "io/snapshot.hpp"

namespace geosph {

// Empty when identical, else the first field that differs.
inline std::string snapshot_difference(const SnapshotData& a, const SnapshotData& b) {
  if (a.dimension != b.dimension) return "dimension";
  if (a.step != b.step) return "step (" + std::to_string(a.step) + " vs " + std::to_string(b.step) + ")";
  if (a.time != b.time) return "time";
  if (a.size() != b.size()) return "particle count";
  if (a.escaped_soil != b.escaped_soil || a.escaped_fluid != b.escaped_fluid) return "escaped counts";
  const struct {
    const char* name;
    const std::vector<Real>& x;
    const std::vector<Real>& y;
  } fields[] = {{"position", a.x, b.x},
                {"velocity", a.v, b.v},
                {"acceleration", a.a, b.a},
                {"mass", a.m, b.m},
                {"density", a.rho, b.rho},
                {"density_rate", a.drho, b.drho},
                {"pressure", a.p, b.p},
                {"stress", a.stress, b.stress},
                {"stress_rate", a.stress_rate, b.stress_rate},
                {"plastic_strain", a.plastic_strain, b.plastic_strain},
                {"plastic_strain_rate", a.plastic_strain_rate, b.plastic_strain_rate},
                {"reference_position", a.reference, b.reference},
                {"friction_load", a.friction_load, b.friction_load},
                {"porosity", a.porosity, b.porosity}};
  for (const auto& f : fields)
    if (f.x != f.y) return f.name;
  if (a.material != b.material) return "material";
  if (a.kind != b.kind) return "kind";
  return "";
}

}  // namespace geosph
