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
  for (const auto& f : a.fields) {  // every dataset, both ways
    const SnapshotField* g = b.find(f.name);
    if (!g || g->integer != f.integer || g->cols != f.cols || g->real != f.real || g->ints != f.ints) return f.name;
  }
  for (const auto& g : b.fields)
    if (!a.find(g.name)) return g.name;
  if (a.tables.size() != b.tables.size()) return "tables";
  for (const auto& f : a.tables) {
    const SnapshotField* g = b.table(f.name);
    if (!g || g->integer != f.integer || g->cols != f.cols || g->real != f.real || g->ints != f.ints) return "table " + f.name;
  }
  return "";
}

}  // namespace geosph
