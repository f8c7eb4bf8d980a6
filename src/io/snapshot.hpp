// Particle snapshots: HDF5 files `particles_NNNNNN.h5` with the full state needed to restart
// bit-identically, and `particles.xdmf`, the index that ParaView opens.
// Vectors are stored as N x 3 (z = 0 in 2D) so ParaView reads them as vectors.
#pragma once
#include <string>
#include <vector>

#include "core/real.hpp"

namespace geosph {

struct SnapshotData {
  int dimension = 2;
  double time = 0;
  long step = 0;
  int index = 0;                 // snapshot number
  int escaped_soil = 0, escaped_fluid = 0;  // particles removed so far for leaving the domain
  std::vector<Real> x, v, a;     // 3 per particle
  std::vector<Real> m, rho, drho, p;
  std::vector<int> material, kind;
  // soil cases only (empty otherwise); tensors as N x 6 in XDMF Tensor6 order xx xy xz yy yz zz
  std::vector<Real> stress, stress_rate, plastic_strain, plastic_strain_rate, reference;
  std::vector<Real> friction_load;  // state of the soil walls' friction (soil/soil_rates.cpp)
  std::vector<Real> porosity;       // coupled soil-water cases only: the smoothed porosity n
  std::size_t size() const { return m.size(); }
  bool has_soil() const { return !stress.empty(); }
  bool has_porosity() const { return !porosity.empty(); }
};

// Writes atomically (temporary name, then rename). Throws RunError on failure.
void write_snapshot(const std::string& path, const SnapshotData& s);
// Throws InputError naming the file when it is missing or not a GeoSPH snapshot.
SnapshotData read_snapshot(const std::string& path);
// Only the time and the particle count (cheap: no datasets read). False if not a snapshot.
bool read_snapshot_header(const std::string& path, double& time, std::size_t& particles, bool& soil);

struct XdmfEntry {
  std::string file;  // relative to the xdmf
  double time;
  std::size_t particles;
  bool soil = false;  // holds the soil fields (stress, plastic strain, displacement reference)
  bool porous = false;  // holds the porosity (coupled soil-water cases)
};
void write_xdmf(const std::string& path, const std::vector<XdmfEntry>& entries);

}  // namespace geosph
