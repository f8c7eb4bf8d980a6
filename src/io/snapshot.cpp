#include "io/snapshot.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include "io/text_files.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

hid_t real_type() {
  return std::is_same<Real, float>::value ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
}

// Datasets are written without modification times so that identical states give identical files.
template <class T>
void write_dataset(hid_t file, const char* name, const std::vector<T>& data, hsize_t cols,
                   hid_t type) {
  const hsize_t rows = cols ? data.size() / cols : 0;
  hsize_t dims[2] = {rows, cols};
  hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, 0);
  hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  herr_t err = ds < 0 ? -1 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  if (err < 0) throw RunError(std::string("HDF5: cannot write dataset ") + name);
}

template <class T>
void write_attribute(hid_t file, const char* name, T value, hid_t type) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t at = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(at, type, &value);
  H5Aclose(at);
  H5Sclose(space);
}

template <class T>
bool read_attribute(hid_t file, const char* name, T& value, hid_t type) {
  if (H5Aexists(file, name) <= 0) return false;
  hid_t at = H5Aopen(file, name, H5P_DEFAULT);
  const bool ok = H5Aread(at, type, &value) >= 0;
  H5Aclose(at);
  return ok;
}

// Reads dataset `name` of `file` into f (its columns from the shape, integer or real from the
// type); false when it is not a particle dataset of this build's precision.
bool read_field(hid_t file, const char* name, SnapshotField& f, std::string& why) {
  hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) return false;
  hid_t space = H5Dget_space(ds), type = H5Dget_type(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  hsize_t dims[2] = {0, 1};
  bool ok = rank == 1 || rank == 2;
  if (ok) H5Sget_simple_extent_dims(space, dims, nullptr);
  const H5T_class_t cls = H5Tget_class(type);
  f.name = name;
  f.cols = rank == 2 ? int(dims[1]) : 1;
  f.integer = cls == H5T_INTEGER;
  if (ok && cls == H5T_FLOAT && H5Tget_size(type) != sizeof(Real)) {
    why = std::string("dataset '") + name + "' is " +
          (H5Tget_size(type) == 4 ? "float" : "double") + " but this build is " +
          (sizeof(Real) == 4 ? "float" : "double") + " (restart with the same precision)";
    ok = false;
  }
  ok = ok && (cls == H5T_INTEGER || cls == H5T_FLOAT);
  const std::size_t count = std::size_t(dims[0]) * std::size_t(f.cols);
  if (ok && f.integer) {
    f.ints.resize(count);
    ok = H5Dread(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.ints.data()) >= 0;
  } else if (ok) {
    f.real.resize(count);
    ok = H5Dread(ds, real_type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, f.real.data()) >= 0;
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(ds);
  return ok;
}

const std::vector<Real> no_reals;
const std::vector<int> no_ints;

}  // namespace

const SnapshotField* SnapshotData::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

const SnapshotField* SnapshotData::table(const std::string& name) const {
  for (const auto& f : tables)
    if (f.name == name) return &f;
  return nullptr;
}

const std::vector<Real>& SnapshotData::real(const std::string& name) const {
  const SnapshotField* f = find(name);
  return f && !f->integer ? f->real : no_reals;
}

const std::vector<int>& SnapshotData::ints(const std::string& name) const {
  const SnapshotField* f = find(name);
  return f && f->integer ? f->ints : no_ints;
}

// Writes an HDF5 file through a temporary beside it, renamed into place once complete, so a
// reader never sees half a file; fill(file) writes the contents; `what` names it in errors.
template <class Fill>
void write_h5_atomically(const std::string& path, const char* what, const Fill& fill) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file < 0)
    throw RunError(path + ": cannot create the " + what + " file (is the folder writable?)");
  try {
    fill(file);
  } catch (...) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  if (H5Fclose(file) < 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RunError(path + ": cannot finish the " + what + " file");
  }
}

void write_snapshot(const std::string& path, const SnapshotData& s) {
  write_h5_atomically(path, "snapshot", [&](hid_t file) {
    write_attribute(file, "time", s.time, H5T_NATIVE_DOUBLE);
    write_attribute(file, "step", static_cast<long long>(s.step), H5T_NATIVE_LLONG);
    write_attribute(file, "snapshot", s.index, H5T_NATIVE_INT);
    write_attribute(file, "dimension", s.dimension, H5T_NATIVE_INT);
    write_attribute(file, "escaped_soil", s.escaped_soil, H5T_NATIVE_INT);
    write_attribute(file, "escaped_fluid", s.escaped_fluid, H5T_NATIVE_INT);
    for (const auto& f : s.fields) {
      if (f.integer)
        write_dataset(file, f.name.c_str(), f.ints, hsize_t(f.cols), H5T_NATIVE_INT);
      else
        write_dataset(file, f.name.c_str(), f.real, hsize_t(f.cols), real_type());
    }
    for (const auto& f : s.tables) {
      const std::string name = "table_" + f.name;
      if (f.integer)
        write_dataset(file, name.c_str(), f.ints, hsize_t(f.cols), H5T_NATIVE_INT);
      else
        write_dataset(file, name.c_str(), f.real, hsize_t(f.cols), real_type());
    }
  });
}

SnapshotData read_snapshot(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (::access(path.c_str(), R_OK) != 0) throw InputError(path + ": snapshot file not found");
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw InputError(path + ": not an HDF5 file");
  SnapshotData s;
  long long step = 0;
  bool ok = read_attribute(file, "time", s.time, H5T_NATIVE_DOUBLE) &&
            read_attribute(file, "step", step, H5T_NATIVE_LLONG) &&
            read_attribute(file, "snapshot", s.index, H5T_NATIVE_INT) &&
            read_attribute(file, "dimension", s.dimension, H5T_NATIVE_INT);
  s.step = long(step);
  read_attribute(file, "escaped_soil", s.escaped_soil, H5T_NATIVE_INT);  // optional: 0 when absent
  read_attribute(file, "escaped_fluid", s.escaped_fluid, H5T_NATIVE_INT);
  std::string why;
  H5G_info_t info;
  ok = ok && H5Gget_info(file, &info) >= 0;
  for (hsize_t k = 0; ok && k < info.nlinks; ++k) {
    char name[256];
    if (H5Lget_name_by_idx(file, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                           H5P_DEFAULT) < 0) {
      ok = false;
      break;
    }
    SnapshotField f;
    ok = read_field(file, name, f, why);
    const bool table = std::string(name).rfind("table_", 0) == 0;
    if (ok && table) {
      f.name = f.name.substr(6);
      s.tables.push_back(std::move(f));
    } else if (ok) {
      s.fields.push_back(std::move(f));
    }
  }
  H5Fclose(file);
  // every dataset one row per particle
  const SnapshotField* mass = s.find("mass");
  ok = ok && mass && s.find("position") && (s.find("kind") || s.has_grains());
  for (const auto& f : s.fields)
    ok = ok && (f.integer ? f.ints.size() : f.real.size()) == s.size() * std::size_t(f.cols);
  if (!ok)
    throw InputError(path + ": not a complete GeoSPH snapshot (" +
                     (why.empty() ? std::string("missing or mismatched datasets") : why) + ")");
  return s;
}

bool read_snapshot_header(const std::string& path, double& time, std::size_t& particles,
                          bool& soil) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (::access(path.c_str(), R_OK) != 0) return false;
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return false;
  bool ok = read_attribute(file, "time", time, H5T_NATIVE_DOUBLE) &&
            H5Lexists(file, "mass", H5P_DEFAULT) > 0;
  if (ok) {
    hid_t ds = H5Dopen2(file, "mass", H5P_DEFAULT);
    hid_t space = H5Dget_space(ds);
    particles = std::size_t(H5Sget_simple_extent_npoints(space));
    H5Sclose(space);
    H5Dclose(ds);
    soil = H5Lexists(file, "stress", H5P_DEFAULT) > 0;
  }
  H5Fclose(file);
  return ok;
}

XdmfEntry xdmf_entry(const std::string& file, const SnapshotData& s) {
  XdmfEntry e{file, s.time, s.size(), {}};
  for (const auto& f : s.fields)
    if (f.shown != FieldIo::Shown::No) e.datasets.push_back({f.name, f.cols, f.shown, f.integer});
  return e;
}

namespace {

// Rows of dataset `name` in the HDF5 file at `path`; -1 when either is missing.
long long dataset_rows(const std::string& path, const char* name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (::access(path.c_str(), R_OK) != 0) return -1;
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return -1;
  long long rows = -1;
  if (H5Lexists(file, name, H5P_DEFAULT) > 0) {
    hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
    hid_t space = H5Dget_space(ds);
    if (H5Sget_simple_extent_ndims(space) == 1) rows = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    H5Dclose(ds);
  }
  H5Fclose(file);
  return rows;
}

// `path` holding dataset "vertex" = 0, 1, ..., n - 1, written atomically like a snapshot.
void write_vertices(const std::string& path, std::size_t n) {
  std::vector<int> vertex(n);
  for (std::size_t i = 0; i < n; ++i) vertex[i] = int(i);
  write_h5_atomically(path, "XDMF vertex", [&](hid_t file) {
    write_dataset(file, "vertex", vertex, 1, H5T_NATIVE_INT);
  });
}

}  // namespace

// Each grid's topology is n one-node Polyvertex cells, 0 ... n - 1, read as the first n values
// (a HyperSlab) of one vertex file per folder. The Xdmf3 readers (ParaView's Xdmf3ReaderS/T)
// make no cells of a Polyvertex without connectivity, and points without cells are drawn as
// nothing; only the legacy XDMFReader made one cell per point. One file of the largest count
// rather than an index dataset in every snapshot: the snapshots stay as they are, and counts only
// fall (particles leave, none enter), so it is written once a run, before the index names it.
void write_xdmf(const std::string& path, const std::vector<XdmfEntry>& entries) {
  const char* prec = std::is_same<Real, float>::value ? "4" : "8";
  std::size_t most = 0;
  for (const auto& e : entries) most = std::max(most, e.particles);
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  if (dataset_rows(folder + xdmf_vertex_file, "vertex") != (long long)most)
    write_vertices(folder + xdmf_vertex_file, most);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries) {
    const std::size_t n = e.particles;
    auto item = [&](const XdmfEntry::Dataset& d) {
      std::ostringstream s;
      s << "<DataItem Dimensions=\"" << n;
      if (d.cols > 1) s << " " << d.cols;
      s << "\" NumberType=\"" << (d.integer ? "Int" : "Float") << "\" Precision=\""
        << (d.integer ? "4" : prec) << "\" Format=\"HDF\">" << e.file << ":/" << d.name
        << "</DataItem>";
      return s.str();
    };
    x << "<Grid Name=\"t\" GridType=\"Uniform\">\n<Time Value=\"" << e.time << "\"/>\n"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\">\n"
      << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << "\">"  // start, stride, count
      << "<DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 " << n << "</DataItem>"
      << "<DataItem Dimensions=\"" << most
      << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << xdmf_vertex_file
      << ":/vertex</DataItem></DataItem>\n</Topology>\n";
    for (const auto& d : e.datasets)
      if (d.shown == FieldIo::Shown::Geometry)
        x << "<Geometry GeometryType=\"XYZ\">" << item(d) << "</Geometry>\n";
    for (const auto& d : e.datasets) {
      const char* type = d.shown == FieldIo::Shown::Vector    ? "Vector"
                         : d.shown == FieldIo::Shown::Tensor6 ? "Tensor6"
                         : d.shown == FieldIo::Shown::Scalar  ? "Scalar"
                                                              : nullptr;
      if (!type) continue;
      x << "<Attribute Name=\"" << d.name << "\" AttributeType=\"" << type << "\" Center=\"Node\">"
        << item(d) << "</Attribute>\n";
    }
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  write_file_atomically(path, x.str());
}

}  // namespace geosph
