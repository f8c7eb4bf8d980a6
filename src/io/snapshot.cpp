#include "io/snapshot.hpp"

#include <hdf5.h>

#include <cstdio>
#include <sstream>
#include <type_traits>
#include <unistd.h>

#include "io/text_files.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

hid_t real_type() { return std::is_same<Real, float>::value ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE; }

// Datasets are written without modification times so that identical states give identical files.
template <class T>
void write_dataset(hid_t file, const char* name, const std::vector<T>& data, hsize_t cols, hid_t type) {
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

template <class T>
bool read_dataset(hid_t file, const char* name, std::vector<T>& data, std::size_t count, hid_t type) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return false;
  hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) return false;
  hid_t space = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  bool ok = std::size_t(n) == count;
  if (ok) {
    data.resize(count);
    ok = H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) >= 0;
  }
  H5Dclose(ds);
  return ok;
}

}  // namespace

void write_snapshot(const std::string& path, const SnapshotData& s) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file < 0) throw RunError(path + ": cannot create snapshot (is the folder writable?)");
  try {
    write_attribute(file, "time", s.time, H5T_NATIVE_DOUBLE);
    write_attribute(file, "step", static_cast<long long>(s.step), H5T_NATIVE_LLONG);
    write_attribute(file, "snapshot", s.index, H5T_NATIVE_INT);
    write_attribute(file, "dimension", s.dimension, H5T_NATIVE_INT);
    write_attribute(file, "escaped_soil", s.escaped_soil, H5T_NATIVE_INT);
    write_attribute(file, "escaped_fluid", s.escaped_fluid, H5T_NATIVE_INT);
    const hid_t rt = real_type();
    write_dataset(file, "position", s.x, 3, rt);
    write_dataset(file, "velocity", s.v, 3, rt);
    write_dataset(file, "acceleration", s.a, 3, rt);
    write_dataset(file, "mass", s.m, 1, rt);
    write_dataset(file, "density", s.rho, 1, rt);
    write_dataset(file, "density_rate", s.drho, 1, rt);
    write_dataset(file, "pressure", s.p, 1, rt);
    write_dataset(file, "material", s.material, 1, H5T_NATIVE_INT);
    write_dataset(file, "kind", s.kind, 1, H5T_NATIVE_INT);
    if (s.has_soil()) {
      write_dataset(file, "stress", s.stress, 6, rt);
      write_dataset(file, "stress_rate", s.stress_rate, 6, rt);
      write_dataset(file, "plastic_strain", s.plastic_strain, 1, rt);
      write_dataset(file, "plastic_strain_rate", s.plastic_strain_rate, 1, rt);
      write_dataset(file, "reference_position", s.reference, 3, rt);
      write_dataset(file, "friction_load", s.friction_load, 1, rt);
    }
    if (s.has_porosity()) write_dataset(file, "porosity", s.porosity, 1, rt);
  } catch (...) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  if (H5Fclose(file) < 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RunError(path + ": cannot finish the snapshot file");
  }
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
  std::size_t n = 0;
  if (ok && H5Lexists(file, "mass", H5P_DEFAULT) > 0) {
    hid_t ds = H5Dopen2(file, "mass", H5P_DEFAULT);
    hid_t space = H5Dget_space(ds);
    n = std::size_t(H5Sget_simple_extent_npoints(space));
    H5Sclose(space);
    H5Dclose(ds);
  }
  const hid_t rt = real_type();
  ok = ok && read_dataset(file, "position", s.x, 3 * n, rt) &&
       read_dataset(file, "velocity", s.v, 3 * n, rt) &&
       read_dataset(file, "acceleration", s.a, 3 * n, rt) && read_dataset(file, "mass", s.m, n, rt) &&
       read_dataset(file, "density", s.rho, n, rt) &&
       read_dataset(file, "density_rate", s.drho, n, rt) &&
       read_dataset(file, "pressure", s.p, n, rt) &&
       read_dataset(file, "material", s.material, n, H5T_NATIVE_INT) &&
       read_dataset(file, "kind", s.kind, n, H5T_NATIVE_INT);
  if (ok && H5Lexists(file, "stress", H5P_DEFAULT) > 0)
    ok = read_dataset(file, "stress", s.stress, 6 * n, rt) &&
         read_dataset(file, "stress_rate", s.stress_rate, 6 * n, rt) &&
         read_dataset(file, "plastic_strain", s.plastic_strain, n, rt) &&
         read_dataset(file, "plastic_strain_rate", s.plastic_strain_rate, n, rt) &&
         read_dataset(file, "reference_position", s.reference, 3 * n, rt) &&
         read_dataset(file, "friction_load", s.friction_load, n, rt);
  if (ok && H5Lexists(file, "porosity", H5P_DEFAULT) > 0) ok = read_dataset(file, "porosity", s.porosity, n, rt);
  H5Fclose(file);
  if (!ok)
    throw InputError(path + ": not a complete GeoSPH snapshot (missing or mismatched datasets; "
                            "written with another precision?)");
  return s;
}

bool read_snapshot_header(const std::string& path, double& time, std::size_t& particles, bool& soil) {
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

void write_xdmf(const std::string& path, const std::vector<XdmfEntry>& entries) {
  const char* prec = std::is_same<Real, float>::value ? "4" : "8";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries) {
    const std::size_t n = e.particles;
    auto item = [&](const char* ds, int cols, const char* type, const char* p) {
      std::ostringstream s;
      s << "<DataItem Dimensions=\"" << n;
      if (cols > 1) s << " " << cols;
      s << "\" NumberType=\"" << type << "\" Precision=\"" << p << "\" Format=\"HDF\">" << e.file
        << ":/" << ds << "</DataItem>";
      return s.str();
    };
    x << "<Grid Name=\"t\" GridType=\"Uniform\">\n<Time Value=\"" << e.time << "\"/>\n"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "<Geometry GeometryType=\"XYZ\">" << item("position", 3, "Float", prec) << "</Geometry>\n";
    const char* vecs[] = {"velocity", "acceleration"};
    for (const char* v : vecs)
      x << "<Attribute Name=\"" << v << "\" AttributeType=\"Vector\" Center=\"Node\">"
        << item(v, 3, "Float", prec) << "</Attribute>\n";
    const char* scalars[] = {"density", "pressure", "mass"};
    for (const char* v : scalars)
      x << "<Attribute Name=\"" << v << "\" AttributeType=\"Scalar\" Center=\"Node\">"
        << item(v, 1, "Float", prec) << "</Attribute>\n";
    if (e.soil) {
      x << "<Attribute Name=\"stress\" AttributeType=\"Tensor6\" Center=\"Node\">"
        << item("stress", 6, "Float", prec) << "</Attribute>\n"
        << "<Attribute Name=\"plastic_strain\" AttributeType=\"Scalar\" Center=\"Node\">"
        << item("plastic_strain", 1, "Float", prec) << "</Attribute>\n"
        << "<Attribute Name=\"reference_position\" AttributeType=\"Vector\" Center=\"Node\">"
        << item("reference_position", 3, "Float", prec) << "</Attribute>\n";
    }
    if (e.porous)
      x << "<Attribute Name=\"porosity\" AttributeType=\"Scalar\" Center=\"Node\">"
        << item("porosity", 1, "Float", prec) << "</Attribute>\n";
    const char* ints[] = {"material", "kind"};
    for (const char* v : ints)
      x << "<Attribute Name=\"" << v << "\" AttributeType=\"Scalar\" Center=\"Node\">"
        << item(v, 1, "Int", "4") << "</Attribute>\n";
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  write_file_atomically(path, x.str());
}

}  // namespace geosph
