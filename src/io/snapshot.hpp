// Particle snapshots: HDF5 files `particles_NNNNNN.h5` with the full state needed to restart
// bit-identically, and `particles.xdmf`, the index that ParaView opens (with `xdmf_vertices.h5`).
// Vectors are stored as N x 3 (z = 0 in 2D) so ParaView reads them as vectors.
#pragma once
#include <string>
#include <vector>

#include "core/field_io.hpp"
#include "core/real.hpp"

namespace geosph {

// One dataset: `cols` values per particle (vectors 3, z = 0 in 2D; tensors 6 in XDMF Tensor6 order
// xx xy xz yy yz zz), real or integer.
struct SnapshotField {
  std::string name;
  int cols = 1;
  FieldIo::Shown shown = FieldIo::Shown::No;  // how the XDMF index shows it
  bool integer = false;
  std::vector<Real> real;  // when !integer
  std::vector<int> ints;   // when integer
};

// A snapshot: the header and the datasets Particles::for_each_field lists (core/particles.hpp),
// in its order; nothing here names a field, so a new one needs no edit in io/.
struct SnapshotData {
  int dimension = 2;
  double time = 0;
  long step = 0;
  int index = 0;                            // snapshot number
  int escaped_soil = 0, escaped_fluid = 0;  // particles removed so far for leaving the domain
  std::vector<SnapshotField> fields;
  // Tables with their own row count (not one row per particle), stored as datasets "table_NAME":
  // the grains' wall state (restart) and contact network (force chains). Not shown by XDMF.
  std::vector<SnapshotField> tables;
  const SnapshotField* table(const std::string& name) const;

  const SnapshotField* find(const std::string& name) const;
  // A dataset's values, empty when the snapshot lacks it.
  const std::vector<Real>& real(const std::string& name) const;
  const std::vector<int>& ints(const std::string& name) const;
  // Readers' shorthands.
  const std::vector<Real>& x() const { return real("position"); }
  const std::vector<Real>& v() const { return real("velocity"); }
  const std::vector<Real>& m() const { return real("mass"); }
  const std::vector<Real>& rho() const { return real("density"); }
  const std::vector<Real>& p() const { return real("pressure"); }
  const std::vector<int>& kind() const { return ints("kind"); }
  const std::vector<Real>& stress() const { return real("stress"); }
  const std::vector<Real>& reference() const { return real("reference_position"); }
  const std::vector<Real>& porosity() const { return real("porosity"); }
  std::size_t size() const { return m().size(); }
  bool has_soil() const { return find("stress") != nullptr; }
  bool has_porosity() const { return find("porosity") != nullptr; }
  bool has_grains() const { return find("radius") != nullptr; }  // DEM grains, not SPH particles
};

// Writes atomically (temporary name, then rename). Throws RunError on failure.
void write_snapshot(const std::string& path, const SnapshotData& s);
// Reads every dataset of the file. Throws InputError naming the file when it is missing or not a
// GeoSPH snapshot.
SnapshotData read_snapshot(const std::string& path);
// Only the time and the particle count (cheap: no datasets read). False if not a snapshot.
bool read_snapshot_header(const std::string& path, double& time, std::size_t& particles,
                          bool& soil);

// One snapshot in the index: its file, time, size and the datasets ParaView is shown.
struct XdmfEntry {
  std::string file;  // relative to the xdmf
  double time;
  std::size_t particles;
  struct Dataset {
    std::string name;
    int cols;
    FieldIo::Shown shown;
    bool integer;
  };
  std::vector<Dataset> datasets;
};
// The entry of snapshot s written to `file`.
XdmfEntry xdmf_entry(const std::string& file, const SnapshotData& s);
// Writes the index at `path` (atomically) and, when missing or of another length, the vertex file
// beside it that its topologies read (0 ... largest count - 1: every XDMF reader then makes one
// cell per particle). Not particles_*.h5, which tools read as snapshots.
constexpr const char* xdmf_vertex_file = "xdmf_vertices.h5";
void write_xdmf(const std::string& path, const std::vector<XdmfEntry>& entries);

}  // namespace geosph
