#include "dem/dem_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "dem/contact_table.hpp"
#include "dem/packing.hpp"
#include "io/field_transfer.hpp"
#include "util/error.hpp"

namespace geosph {

template <int D>
DemSimulation<D>::DemSimulation(const Case& c) : case_(c) {
  const std::vector<GrainSeed> seeds = pack_grains(c);
  const int n = int(seeds.size());
  const int nw = int(c.dem.walls.size());
  G_.allocate(n, c.dem.contact_slots, nw);
  G_.n = n;
  double rmin = 1e300, rmax = 0;
  {
    auto x = Kokkos::create_mirror_view(G_.x);
    auto v = Kokkos::create_mirror_view(G_.v);
    auto w = Kokkos::create_mirror_view(G_.w);
    auto r = Kokkos::create_mirror_view(G_.radius);
    auto m = Kokkos::create_mirror_view(G_.m);
    auto I = Kokkos::create_mirror_view(G_.inertia);
    auto mat = Kokkos::create_mirror_view(G_.mat);
    auto id = Kokkos::create_mirror_view(G_.id);
    for (int i = 0; i < n; ++i) {
      const GrainSeed& s = seeds[i];
      for (int a = 0; a < D; ++a) {
        x(i, a) = Real(s.x[a]);
        v(i, a) = Real(s.v[a]);
      }
      if (D == 3) for (int a = 0; a < 3; ++a) w(i, a) = Real(s.w[a]);
      else w(i, 0) = Real(s.w[2]);
      const double rho = c.dem.materials[s.mat].density;
      // spheres in 3D; disks of unit thickness (1 m) in 2D
      const double mass = D == 3 ? rho * 4.0 / 3.0 * M_PI * s.r * s.r * s.r : rho * M_PI * s.r * s.r;
      r(i) = Real(s.r);
      m(i) = Real(mass);
      I(i) = Real((D == 3 ? 0.4 : 0.5) * mass * s.r * s.r);
      mat(i) = s.mat;
      id(i) = i;
      rmin = std::min(rmin, s.r);
      rmax = std::max(rmax, s.r);
    }
    Kokkos::deep_copy(G_.x, x);
    Kokkos::deep_copy(G_.v, v);
    Kokkos::deep_copy(G_.w, w);
    Kokkos::deep_copy(G_.radius, r);
    Kokkos::deep_copy(G_.m, m);
    Kokkos::deep_copy(G_.inertia, I);
    Kokkos::deep_copy(G_.mat, mat);
    Kokkos::deep_copy(G_.id, id);
  }
  // contact laws
  const int nm = int(c.dem.materials.size());
  prm_.materials = nm;
  prm_.n_walls = nw;
  prm_.laws = Kokkos::View<ContactLaw*>("geosph::dem::laws", nm * nm);
  prm_.wall_laws = Kokkos::View<ContactLaw*>("geosph::dem::wall_laws", std::max(1, nw * nm));
  prm_.walls = Kokkos::View<WallPlane*>("geosph::dem::walls", std::max(1, nw));
  {
    auto lh = Kokkos::create_mirror_view(prm_.laws);
    for (int p = 0; p < nm; ++p)
      for (int q = 0; q < nm; ++q) lh(p * nm + q) = make_contact_law(c, p, q);
    Kokkos::deep_copy(prm_.laws, lh);
    auto wl = Kokkos::create_mirror_view(prm_.wall_laws);
    auto wh = Kokkos::create_mirror_view(prm_.walls);
    for (int k = 0; k < nw; ++k) {
      const GrainWallSpec& ws = c.dem.walls[k];
      for (int a = 0; a < D; ++a) {
        wh(k).p[a] = Real(ws.point[a]);
        wh(k).n[a] = Real(ws.normal[a]);
        wh(k).u[a] = Real(ws.velocity[a]);
      }
      for (int p = 0; p < nm; ++p) wl(k * nm + p) = make_contact_law(c, p, ws.material);
    }
    Kokkos::deep_copy(prm_.wall_laws, wl);
    Kokkos::deep_copy(prm_.walls, wh);
  }
  for (int a = 0; a < D; ++a) {
    prm_.gravity[a] = Real(c.gravity[a]);
    prm_.lo[a] = Real(c.domain_min[a]);
    prm_.length[a] = Real(c.domain_max[a] - c.domain_min[a]);
    prm_.periodic[a] = c.periodic[a] ? 1 : 0;
  }
  prm_.local_damping = Real(c.dem.local_damping);
  // time step and skin
  t_crit_ = geosph::critical_time(c, rmin);
  dt_ = c.dem.dt > 0 ? c.dem.dt : c.dem.dt_factor * t_crit_;
  skin_ = c.dem.skin > 0 ? c.dem.skin : 0.2 * rmax;
  bool per[3] = {false, false, false};
  for (int a = 0; a < D; ++a) per[a] = c.periodic[a];
  grid_ = make_cell_grid<D>(c.domain_min.data(), c.domain_max.data(), per, 2 * rmax + skin_);
  if (grid_.ncells < 0) throw InputError(c.file + ": [domain] is too large for the grains' cell grid");
  for (int a = 0; a < D; ++a)
    if (per[a] && grid_.nc[a] < 2 * CellGrid<D>::reach + 1)
      throw InputError(c.file + ": [domain] periodic axis " + std::to_string(a) +
                       " is too short for the largest grain plus skin");
}

template <int D>
void DemSimulation<D>::rebuild_table() {
  const int most = build_grain_table(G_, grid_, old_, Real(skin_));
  ++builds_;
  if (most > G_.slots) {
    std::ostringstream m;
    m << "t = " << time_ << " s (step " << step_ << "): a grain has " << most
      << " neighbours within its radius sum plus the skin (" << skin_ << " m) but the table holds "
      << G_.slots << " per grain: raise [dem] contact_slots (or lower [dem] skin)";
    throw RunError(m.str());
  }
}

template <int D>
void DemSimulation<D>::fail_on_bad_grain() {
  const int i = first_bad_grain(G_, prm_);
  if (i < 0) return;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.x, i, Kokkos::ALL()));
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.v, i, Kokkos::ALL()));
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.id, i));
  std::ostringstream m;
  m << "t = " << time_ << " s (step " << step_ << "): grain " << id() << " is not finite or left the domain: x = (";
  for (int a = 0; a < D; ++a) m << (a ? ", " : "") << x(a);
  m << "), v = (";
  for (int a = 0; a < D; ++a) m << (a ? ", " : "") << v(a);
  m << ") (time step too large for the contact stiffness? [dem] dt_factor)";
  throw RunError(m.str());
}

template <int D>
void DemSimulation<D>::initialise() {
  prm_.time = Real(time_);
  rebuild_table();
  grain_forces(G_, prm_, dt_);
  fail_on_bad_grain();
}

template <int D>
void DemSimulation<D>::advance(double dt) {
  const Real moved2 = kick_drift(G_, prm_, dt);
  time_ += dt;
  ++step_;
  prm_.time = Real(time_);
  if (moved2 >= bad_move) fail_on_bad_grain();
  if (moved2 > Real(0.25 * skin_ * skin_)) rebuild_table();
  grain_forces(G_, prm_, dt);
  kick(G_, dt);
}

template <int D>
std::vector<double> DemSimulation<D>::probe_values() {
  const GrainTotals t = grain_totals(G_, prm_);
  std::vector<double> out;
  for (const auto& pr : case_.probes) {
    switch (pr.type) {
      case ProbeType::KineticEnergy: out.push_back(t.kinetic); break;
      case ProbeType::RotationalEnergy: out.push_back(t.rotational); break;
      case ProbeType::Contacts: out.push_back(t.contacts); break;
      case ProbeType::WallContacts: out.push_back(t.wall_contacts); break;
      case ProbeType::Coordination: {
        // contacts per grain, walls included; without rattlers: grains with fewer than 2
        // contacts and their contacts left out (mechanical coordination, Thornton 2000)
        const double ends = 2 * t.contacts + t.wall_contacts;
        out.push_back(pr.rattlers ? ends / std::max(1, G_.n)
                                  : (ends - t.one_contact) / std::max(1.0, G_.n - t.no_contact - t.one_contact));
        break;
      }
      case ProbeType::UnbalancedForce:
        out.push_back(t.contact_force > 0 ? (t.net_force / std::max(1, G_.n)) /
                                                (t.contact_force / std::max(1.0, t.contacts + t.wall_contacts))
                                          : 0.0);
        break;
      default: out.push_back(0.0); break;  // the parser lets no SPH probe into a grain case
    }
  }
  return out;
}

template <int D>
SnapshotData DemSimulation<D>::capture(int index) const {
  SnapshotData s;
  s.dimension = D;
  s.time = time_;
  s.step = step_;
  s.index = index;
  G_.for_each_field([&](const char*, const auto& view, FieldIo io) {
    if (!io.dataset) return;
    s.fields.push_back(field_to_host(view, G_.n, io));
  });
  return s;
}

template <int D>
void DemSimulation<D>::restore(const SnapshotData& s) {
  if (s.dimension != D)
    throw InputError("snapshot is " + std::to_string(s.dimension) + "D but the case is " + std::to_string(D) + "D");
  if (!s.has_grains()) throw InputError("the snapshot holds SPH particles, and the case holds grains");
  if (int(s.size()) != G_.n)
    throw InputError("snapshot holds " + std::to_string(s.size()) + " grains but the case makes " +
                     std::to_string(G_.n) + " (same case?)");
  G_.for_each_field([&](const char*, auto& view, FieldIo io) {
    if (!io.dataset) return;
    const SnapshotField* f = s.find(io.dataset);
    if (!f) throw InputError(std::string("the snapshot lacks the dataset '") + io.dataset + "' a grain restart needs");
    field_from_host(*f, G_.n, view);
  });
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
      if (it == where.end()) throw InputError("the snapshot's contact table names a grain it does not hold");
      nbr(i, k) = it->second;
    }
  Kokkos::deep_copy(G_.nbr, nbr);
  link_partner_slots(G_);
  time_ = s.time;
  step_ = s.step;
  prm_.time = Real(time_);
}

template class DemSimulation<2>;
template class DemSimulation<3>;

}  // namespace geosph
