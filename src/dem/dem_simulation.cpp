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
    laws_final_.resize(nm * nm);
    laws_prep_.resize(nm * nm);
    for (int p = 0; p < nm; ++p)
      for (int q = 0; q < nm; ++q) {
        laws_final_[p * nm + q] = make_contact_law(c, p, q, false);
        laws_prep_[p * nm + q] = make_contact_law(c, p, q, true);
      }
    wall_laws_final_.resize(std::max(1, nw * nm));
    wall_laws_prep_.resize(std::max(1, nw * nm));
    auto wh = Kokkos::create_mirror_view(prm_.walls);
    for (int k = 0; k < nw; ++k) {
      const GrainWallSpec& ws = c.dem.walls[k];
      for (int a = 0; a < D; ++a) {
        wh(k).p[a] = Real(ws.point[a]);
        wh(k).n[a] = Real(ws.normal[a]);
        wh(k).u[a] = Real(ws.velocity[a]);
        moving_walls_ = moving_walls_ || ws.velocity[a] != 0;
      }
      for (int p = 0; p < nm; ++p) {
        wall_laws_final_[k * nm + p] = make_contact_law(c, p, ws.material, false);
        wall_laws_prep_[k * nm + p] = make_contact_law(c, p, ws.material, true);
      }
    }
    Kokkos::deep_copy(prm_.walls, wh);
    use_laws(c.dem.preparation_end > 0);
  }
  prm_.wall_load = Kokkos::View<double*>("geosph::dem::wall_load", std::max(1, 3 * nw));
  prm_.box = Kokkos::View<BoxControl*>("geosph::dem::box", 1);
  if (c.dem.box.active) {
    const GrainBoxSpec& b = c.dem.box;
    BoxControl bc;
    for (int k = 0; k < nw; ++k)
      if (c.dem.walls[k].box_axis >= 0) bc.wall[c.dem.walls[k].box_axis][c.dem.walls[k].box_side] = k;
    for (int a = 0; a < D; ++a) {
      bc.mode[a] = b.mode[a];
      bc.stress[a] = Real(b.stress[a]);
      bc.strain_rate[a] = Real(b.strain_rate[a]);
    }
    bc.shear_axis = b.shear_axis;
    bc.shear_rate = Real(b.shear_rate);
    bc.lateral_held = b.lateral_held ? 1 : 0;
    bc.shear_start = Real(c.dem.preparation_end);
    bc.gain = Real(b.gain);
    bc.max_speed = Real(b.max_speed);
    auto bh = Kokkos::create_mirror_view(prm_.box);
    bh(0) = bc;
    Kokkos::deep_copy(prm_.box, bh);
    prm_.has_box = 1;
    moving_walls_ = true;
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
void DemSimulation<D>::use_laws(bool preparation) {
  preparing_ = preparation;
  const std::vector<ContactLaw>& a = preparation ? laws_prep_ : laws_final_;
  const std::vector<ContactLaw>& b = preparation ? wall_laws_prep_ : wall_laws_final_;
  auto lh = Kokkos::create_mirror_view(prm_.laws);
  for (std::size_t k = 0; k < a.size(); ++k) lh(k) = a[k];
  Kokkos::deep_copy(prm_.laws, lh);
  auto wl = Kokkos::create_mirror_view(prm_.wall_laws);
  for (std::size_t k = 0; k < b.size(); ++k) wl(k) = b[k];
  Kokkos::deep_copy(prm_.wall_laws, wl);
}

template <int D>
void DemSimulation<D>::rebuild_table() {
  int unpaired = -1;
  const int most = build_grain_table(G_, grid_, old_, Real(skin_), &unpaired);
  ++builds_;
  if (unpaired >= 0) fail_on_unpaired(unpaired);
  if (most > G_.slots) {
    std::ostringstream m;
    m << "t = " << time_ << " s (step " << step_ << "): a grain has " << most
      << " neighbours within its radius sum plus the skin (" << skin_ << " m) but the table holds "
      << G_.slots << " per grain: raise [dem] contact_slots (or lower [dem] skin)";
    throw RunError(m.str());
  }
}

template <int D>
void DemSimulation<D>::fail_on_unpaired(int i) const {
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.id, i));
  std::ostringstream m;
  m << "t = " << time_ << " s (step " << step_ << "): grain " << id()
    << " lists a partner whose contact row does not list it back (a one-sided pair; "
    << "a restart's contact table or the neighbour table is inconsistent)";
  throw RunError(m.str());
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
  rebuild_table();
  grain_forces(G_, prm_, dt_);
  control_walls(G_, prm_, time_, dt_);
  fail_on_bad_grain();
}

template <int D>
void DemSimulation<D>::advance(double dt) {
  const Real moved2 = kick_drift(G_, prm_, dt);
  if (moving_walls_) move_walls(prm_, dt);
  time_ += dt;
  ++step_;
  if (moved2 >= bad_move) fail_on_bad_grain();
  if (moved2 > Real(0.25 * skin_ * skin_)) rebuild_table();
  if (preparing_ && time_ >= case_.dem.preparation_end - 1e-12) use_laws(false);  // once
  grain_forces(G_, prm_, dt);
  kick(G_, dt);
  control_walls(G_, prm_, time_, dt);
}

template <int D>
double DemSimulation<D>::box_length(int axis) const {
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.walls);
  auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.box);
  return double(wh(bh(0).wall[axis][1]).p[axis]) - double(wh(bh(0).wall[axis][0]).p[axis]);
}

template <int D>
std::vector<double> DemSimulation<D>::wall_loads() const {
  auto lh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.wall_load);
  std::vector<double> out(prm_.n_walls);
  for (int k = 0; k < prm_.n_walls; ++k) out[k] = lh(3 * k);
  return out;
}

template <int D>
double DemSimulation<D>::box_probe(const ProbeSpec& pr) {
  double L[3] = {1, 1, 1};
  if (case_.dem.box.active)
    for (int a = 0; a < D; ++a) L[a] = box_length(a);
  double volume = D == 2 ? 1.0 : 1.0;  // 2D: per unit depth (disks are 1 m thick)
  for (int a = 0; a < D; ++a) volume *= L[a];
  switch (pr.type) {
    case ProbeType::BoxLength: return L[pr.axis];
    case ProbeType::WallStress: {
      auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.box);
      double area = 1;
      for (int a = 0; a < D; ++a)
        if (a != pr.axis) area *= L[a];
      return wall_loads()[bh(0).wall[pr.axis][pr.side]] / area;  // compressive positive
    }
    case ProbeType::LoveWeber: return grain_tensors(G_, prm_).love_weber[pr.component] / volume;
    case ProbeType::Fabric: {
      const GrainTensors t = grain_tensors(G_, prm_);
      return t.contacts > 0 ? t.fabric[pr.component] / t.contacts : 0.0;
    }
    case ProbeType::Porosity: return 1 - grain_tensors(G_, prm_).solid_volume / volume;
    default: return 0;
  }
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
      case ProbeType::WallStress:
      case ProbeType::BoxLength:
      case ProbeType::LoveWeber:
      case ProbeType::Fabric:
      case ProbeType::Porosity: out.push_back(box_probe(pr)); break;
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
  // walls: point and velocity (restart state)
  SnapshotField walls;
  walls.name = "walls";
  walls.cols = 6;
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.walls);
  for (int k = 0; k < prm_.n_walls; ++k) {
    for (int a = 0; a < 3; ++a) walls.real.push_back(wh(k).p[a]);
    for (int a = 0; a < 3; ++a) walls.real.push_back(wh(k).u[a]);
  }
  s.tables.push_back(walls);
  s.tables.push_back(contact_network());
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
  const SnapshotField* walls = s.table("walls");
  if (!walls || walls->integer || walls->cols != 6 || int(walls->real.size()) != 6 * prm_.n_walls)
    throw InputError("the snapshot's wall table does not match the case's " + std::to_string(prm_.n_walls) + " walls");
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), prm_.walls);
  for (int k = 0; k < prm_.n_walls; ++k)
    for (int a = 0; a < 3; ++a) {
      wh(k).p[a] = walls->real[6 * k + a];
      wh(k).u[a] = walls->real[6 * k + 3 + a];
    }
  Kokkos::deep_copy(prm_.walls, wh);
  use_laws(case_.dem.preparation_end > 0 && s.time < case_.dem.preparation_end - 1e-12);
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
  const int unpaired = link_partner_slots(G_);
  if (unpaired >= 0) fail_on_unpaired(unpaired);
  time_ = s.time;
  step_ = s.step;
  if (prm_.has_box) {  // the wall loads the servo reads were of the state the snapshot holds
    auto lh = Kokkos::create_mirror_view(prm_.wall_load);
    Kokkos::deep_copy(lh, 0.0);
    Kokkos::deep_copy(prm_.wall_load, lh);
  }
}

template <int D>
SnapshotField DemSimulation<D>::contact_network() const {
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
        if (prm_.periodic[a]) {
          if (d[a] > 0.5 * prm_.length[a]) d[a] -= prm_.length[a];
          else if (d[a] < -0.5 * prm_.length[a]) d[a] += prm_.length[a];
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
      for (int a = 0; a < 3; ++a) t.real.push_back(Real(a < D ? double(x(i, a)) + la * d[a] / dist : 0.0));
    }
  return t;
}

template class DemSimulation<2>;
template class DemSimulation<3>;

}  // namespace geosph
