// State I/O: capture (a snapshot of the state: every field the stores declare a dataset for,
// through io/field_transfer.hpp, plus the grains' walls and force network) and restore (a
// restart continues bit for bit).
#include <map>
#include <type_traits>

#include "boundary/adami_wall.hpp"
#include "coupling/porosity.hpp"
#include "io/field_transfer.hpp"
#include "sim/system.hpp"
#include "util/error.hpp"

namespace geosph {

namespace {
// Stress-like tensors are stored xx yy zz xy xz yz and written in XDMF's Tensor6 order
// xx xy xz yy yz zz: snapshot column k holds storage column tensor6_order[k].
constexpr int tensor6_order[6] = {0, 3, 4, 1, 5, 2};
template <class V>
const int* tensor_columns(const V& view) {
  if constexpr (int(V::rank) == 2)
    return view.extent(1) == 6 ? tensor6_order : nullptr;
  else
    return nullptr;
}
}  // namespace

template <int D>
SnapshotData System<D>::capture(int index) const {
  SnapshotData s;
  s.dimension = D;
  s.time = time_;
  s.step = step_;
  s.index = index;
  s.escaped_soil = escaped_soil_;
  s.escaped_fluid = escaped_fluid_;
  if (has_sph_) capture_sph(s);
  if (has_grains_) capture_grains(s);
  return s;
}

template <int D>
void System<D>::capture_sph(SnapshotData& s) const {
  const int n = P_.n;
  P_.for_each_field([&](const char*, const auto& view, FieldIo io) {
    if (!io.dataset) return;
    s.fields.push_back(field_to_host(view, n, io, tensor_columns(view)));
  });
  if (P_.soil_fields) {  // displacement from the reference position (soil; 0 elsewhere), not read
                         // back
    SnapshotField f;
    f.name = "displacement";
    f.shown = FieldIo::Shown::Vector;
    f.cols = 3;
    const std::vector<Real>& X = s.real("reference_position");  // captured above, N x 3
    const SnapshotField* x = s.find("position");
    const std::vector<int>& kind = s.ints("kind");
    f.real.assign(3 * std::size_t(n), Real(0));
    for (int i = 0; i < n; ++i) {
      if (kind[i] != int(Kind::Soil)) continue;
      Vec<D> d;
      for (int a = 0; a < D; ++a) d[a] = x->real[3 * i + a] - X[3 * i + a];
      grid_.minimum_image(d);
      for (int a = 0; a < D; ++a) f.real[3 * i + a] = d[a];
    }
    s.fields.push_back(std::move(f));
  }
}

template <int D>
void System<D>::capture_grains(SnapshotData& s) const {
  G_.for_each_field([&](const char*, const auto& view, FieldIo io) {
    if (!io.dataset) return;
    s.fields.push_back(field_to_host(view, G_.n, io));
  });
  // walls: point and velocity (restart state)
  SnapshotField walls;
  walls.name = "walls";
  walls.cols = 6;
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.walls);
  for (int k = 0; k < gp_.n_walls; ++k) {
    for (int a = 0; a < 3; ++a) walls.real.push_back(wh(k).p[a]);
    for (int a = 0; a < 3; ++a) walls.real.push_back(wh(k).u[a]);
  }
  s.tables.push_back(walls);
  s.tables.push_back(contact_network());
}

template <int D>
void System<D>::restore(const SnapshotData& s) {
  if (s.dimension != D)
    throw InputError("snapshot is " + std::to_string(s.dimension) + "D but the case is " +
                     std::to_string(D) + "D");
  if (has_grains_) restore_grains(s);
  if (has_sph_) restore_sph(s);
}

template <int D>
void System<D>::restore_sph(const SnapshotData& s) {
  const long escaped = long(s.escaped_soil) + s.escaped_fluid;
  if (s.escaped_soil < 0 || s.escaped_fluid < 0 || long(s.size()) + escaped != P_.n)
    throw InputError("snapshot holds " + std::to_string(s.size()) + " particles (and " +
                     std::to_string(escaped) +
                     " removed for leaving the domain) but the case makes " + std::to_string(P_.n) +
                     " (same case, same dp?)");
  const int n = int(s.size());
  int n_wall = 0, n_soil = 0;
  for (int i = 0; i < n; ++i) {
    n_wall += s.kind()[i] == int(Kind::Wall);
    n_soil += s.kind()[i] == int(Kind::Soil);
  }
  if (n_wall != P_.n_wall)
    throw InputError("snapshot's wall particle count differs from the case's");
  if (n_soil + s.escaped_soil != P_.n_soil)
    throw InputError("snapshot's soil particle count differs from the case's");
  P_.n = n;
  P_.n_soil = n_soil;
  escaped_soil_ = s.escaped_soil;
  escaped_fluid_ = s.escaped_fluid;
  if (s.has_soil() != P_.soil_fields)
    throw InputError(std::string("the snapshot ") + (s.has_soil() ? "holds" : "lacks") +
                     " soil fields but the case " + (P_.soil_fields ? "has" : "has no") + " soil");
  if (s.has_porosity() != P_.coupling_fields)
    throw InputError(std::string("the snapshot ") + (s.has_porosity() ? "holds" : "lacks") +
                     " the porosity but the case " +
                     (P_.coupling_fields ? "couples" : "does not couple") + " soil and water");
  P_.for_each_field([&](const char*, auto& view, FieldIo io) {
    if (!io.dataset) return;
    const SnapshotField* f = s.find(io.dataset);
    if (!f && io.optional) return;
    if (!f)
      throw InputError(std::string("the snapshot lacks the dataset '") + io.dataset +
                       "' this case restarts from");
    field_from_host(*f, n, view, tensor_columns(view));
  });
  time_ = s.time;
  step_ = s.step;
  // The Verlet rows the run had (built from the stored build positions, so the next steps visit
  // neighbours in the same order), unless the snapshot's build positions are too far off to hold
  // (a snapshot of a run without rows); the wall state; the cell list for probes. The stored
  // forces are kept.
  rows_stale_ = true;
  if (skin_ > 0) {
    const Real half = Real(0.5 * skin_);
    if (max_displacement2(grid_, P_.x, P_.x_list, P_.n) < half * half) {
      build_verlet_rows(grid_, P_.x_list, P_.x, P_.n, row_floor());
      rows_stale_ = false;
    }
    update_neighbours();
  }
  build_cell_list(grid_, P_.x, P_.n);
  if (coupled()) {
    build_coupling_grids();
    compute_porosity(P_, grid_c_, grid_cs_, soils_, fluids_, walls_, cp_, true);
  }
  extrapolate_wall_state(P_, grid_, fluids_, walls_, soils_, prm_);
  check_state();
}

template <int D>
void System<D>::restore_grains(const SnapshotData& s) {
  if (!s.has_grains())
    throw InputError("the snapshot holds SPH particles, and the case holds grains");
  if (int(s.size()) != G_.n)
    throw InputError("snapshot holds " + std::to_string(s.size()) + " grains but the case makes " +
                     std::to_string(G_.n) + " (same case?)");
  G_.for_each_field([&](const char*, auto& view, FieldIo io) {
    if (!io.dataset) return;
    const SnapshotField* f = s.find(io.dataset);
    if (!f)
      throw InputError(std::string("the snapshot lacks the dataset '") + io.dataset +
                       "' a grain restart needs");
    field_from_host(*f, G_.n, view);
  });
  const SnapshotField* walls = s.table("walls");
  if (!walls || walls->integer || walls->cols != 6 || int(walls->real.size()) != 6 * gp_.n_walls)
    throw InputError("the snapshot's wall table does not match the case's " +
                     std::to_string(gp_.n_walls) + " walls");
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.walls);
  for (int k = 0; k < gp_.n_walls; ++k)
    for (int a = 0; a < 3; ++a) {
      wh(k).p[a] = walls->real[6 * k + a];
      wh(k).u[a] = walls->real[6 * k + 3 + a];
    }
  Kokkos::deep_copy(gp_.walls, wh);
  use_grain_laws(case_.dem.preparation_end > 0 && s.time < case_.dem.preparation_end - 1e-12);
  // partner storage indices from their ids
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.id);
  std::map<int, int> where;
  for (int i = 0; i < G_.n; ++i) where[id(i)] = i;
  auto nn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.nn);
  auto nid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.nbr_id);
  auto nbr = Kokkos::create_mirror_view(G_.nbr);
  for (int i = 0; i < G_.n; ++i)
    for (int k = 0; k < nn(i); ++k) {
      auto it = where.find(nid(i, k));
      if (it == where.end())
        throw InputError("the snapshot's contact table names a grain it does not hold");
      nbr(i, k) = it->second;
    }
  Kokkos::deep_copy(G_.nbr, nbr);
  const int unpaired = link_partner_slots(G_);
  if (unpaired >= 0) fail_on_unpaired(unpaired);
  time_ = s.time;
  step_ = s.step;
  if (gp_.has_box) {  // the wall loads the servo reads were of the state the snapshot holds
    auto lh = Kokkos::create_mirror_view(gp_.wall_load);
    Kokkos::deep_copy(lh, 0.0);
    Kokkos::deep_copy(gp_.wall_load, lh);
  }
}

template <int D>
SnapshotField System<D>::contact_network() const {
  // touching grain pairs: ids, normal and tangential force magnitudes, contact point
  SnapshotField t;
  t.name = "contacts";
  t.cols = 7;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.x);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.radius);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.id);
  auto nn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.nn);
  auto nbr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.nbr);
  auto up = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.first_upper);
  auto po = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.pair_of);
  auto pf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), G_.pair_f);
  for (int i = 0; i < G_.n; ++i)
    for (int k = up(i); k < nn(i); ++k) {
      const int j = nbr(i, k);
      double d[3] = {0, 0, 0}, dist2 = 0;
      for (int a = 0; a < D; ++a) {
        d[a] = double(x(j, a)) - double(x(i, a));
        if (gp_.periodic[a]) {
          if (d[a] > 0.5 * gp_.length[a])
            d[a] -= gp_.length[a];
          else if (d[a] < -0.5 * gp_.length[a])
            d[a] += gp_.length[a];
        }
        dist2 += d[a] * d[a];
      }
      const double dist = std::sqrt(dist2), reach = double(r(i)) + double(r(j));
      if (dist >= reach) continue;
      double fn = 0, f2 = 0;
      for (int a = 0; a < D; ++a) {
        const double f = pf(po(i, k), a);
        fn -= f * d[a] / dist;
        f2 += f * f;
      }
      const double la = double(r(i)) - 0.5 * (reach - dist);
      t.real.push_back(Real(id(i)));
      t.real.push_back(Real(id(j)));
      t.real.push_back(Real(fn));
      t.real.push_back(Real(std::sqrt(std::max(0.0, f2 - fn * fn))));
      for (int a = 0; a < 3; ++a)
        t.real.push_back(Real(a < D ? double(x(i, a)) + la * d[a] / dist : 0.0));
    }
  return t;
}

#define GEOSPH_STATE_IO(D)                                      \
  template SnapshotData System<D>::capture(int) const;          \
  template void System<D>::capture_sph(SnapshotData&) const;    \
  template void System<D>::capture_grains(SnapshotData&) const; \
  template void System<D>::restore(const SnapshotData&);        \
  template void System<D>::restore_sph(const SnapshotData&);    \
  template void System<D>::restore_grains(const SnapshotData&); \
  template SnapshotField System<D>::contact_network() const;
GEOSPH_STATE_IO(2)
GEOSPH_STATE_IO(3)

}  // namespace geosph
