// Probes: one switch over every probe type, SPH particles' and grains' alike (the case parser
// keeps each type to the store it measures), and the grains' box probes.
#include <algorithm>

#include "diagnostics/probes.hpp"
#include "sim/system.hpp"

namespace geosph {

template <int D>
std::vector<double> System<D>::probe_values() {
  bool needs_grid = probe_points_.extent(0) > 0 || stress_points_.extent(0) > 0;
  for (const auto& pr : case_.probes)
    needs_grid =
        needs_grid || pr.min_fill > 0 || pr.min_thickness > 0 || pr.type == ProbeType::Gauge;
  // once for every probe: the last list was built at the predicted positions
  if (has_sph_ && needs_grid) build_cell_list(grid_, P_.x, P_.n);
  if (probe_points_.extent(0) > 0 || stress_points_.extent(0) > 0) {
    probe_pressure(P_, grid_, prm_.kernel, probe_points_, probe_out_);
    if (P_.soil_fields)
      probe_stress(P_, grid_, prm_.kernel, stress_points_, stress_components_, stress_out_);
  }
  auto ph = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe_out_);
  auto sh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stress_out_);
  const GrainTotals t = has_grains_ ? grain_totals(G_, gp_) : GrainTotals{};
  std::vector<double> out;
  int kp = 0, ks = 0, k = 0;
  for (const auto& pr : case_.probes) {
    const double across = has_sph_ ? probe_across_[k++] : 1.0;
    const int b = pr.soil ? P_.soil_begin() : P_.fluid_begin(),
              e = pr.soil ? P_.soil_end() : P_.fluid_end();
    switch (pr.type) {
      case ProbeType::Pressure:
        out.push_back(ph(kp++));
        break;
      case ProbeType::Stress:
        out.push_back(sh(ks++));
        break;
      case ProbeType::Front:
        if (pr.min_thickness > 0) {
          out.push_back(deposit_front(P_, grid_, pr.axis, Real(pr.min_thickness), Real(pr.window),
                                      Real(across)));
        } else if (pr.min_fill > 0) {
          out.push_back(max_coordinate_bulk(P_, grid_, prm_.kernel, pr.axis, Real(pr.min_fill)));
        } else {
          out.push_back(max_coordinate(P_, b, e, pr.axis));
        }
        break;
      case ProbeType::KineticEnergy:
        if (pr.grains) {
          out.push_back(t.kinetic);
        } else if (pr.min_fill > 0) {
          out.push_back(kinetic_energy_bulk(P_, grid_, prm_.kernel, Real(pr.min_fill)));
        } else {
          out.push_back(kinetic_energy(P_, b, e));
        }
        break;
      case ProbeType::Volume:
        out.push_back(particle_volume(P_, b, e));
        break;
      case ProbeType::Displacement:
        out.push_back(probe_displacement(pr, nullptr));
        break;
      case ProbeType::Surface:
        out.push_back(surface_elevation(P_, Real(pr.x), prm_.kernel.h, Real(0.5 * case_.dp)));
        break;
      case ProbeType::Gauge: {
        const Real at[2] = {Real(pr.x), Real(pr.y)};
        const Real z = gauge_surface(P_, grid_, prm_.kernel, at, Real(case_.domain_min[D - 1]),
                                     Real(case_.domain_max[D - 1]), Real(0.25 * case_.dp));
        out.push_back(double(z) - pr.still_level);
        break;
      }
      case ProbeType::RotationalEnergy:
        out.push_back(t.rotational);
        break;
      case ProbeType::Contacts:
        out.push_back(t.contacts);
        break;
      case ProbeType::WallContacts:
        out.push_back(t.wall_contacts);
        break;
      case ProbeType::Coordination: {
        // contacts per grain, walls included; without rattlers: grains with fewer than 2
        // contacts and their contacts left out (mechanical coordination, Thornton 2000)
        const double ends = 2 * t.contacts + t.wall_contacts;
        out.push_back(pr.rattlers ? ends / std::max(1, G_.n)
                                  : (ends - t.one_contact) /
                                        std::max(1.0, G_.n - t.no_contact - t.one_contact));
        break;
      }
      case ProbeType::UnbalancedForce:
        out.push_back(t.contact_force > 0
                          ? (t.net_force / std::max(1, G_.n)) /
                                (t.contact_force / std::max(1.0, t.contacts + t.wall_contacts))
                          : 0.0);
        break;
      case ProbeType::WallStress:
      case ProbeType::BoxLength:
      case ProbeType::LoveWeber:
      case ProbeType::Fabric:
      case ProbeType::Porosity:
        out.push_back(box_probe(pr));
        break;
      default:
        out.push_back(0.0);
        break;
    }
  }
  return out;
}

template <int D>
double System<D>::probe_displacement(const ProbeSpec& pr, int* count) const {
  Real lo[D], hi[D];
  for (int a = 0; a < D; ++a) {
    lo[a] = Real(std::max(pr.box_min[a], -1e30));
    hi[a] = Real(std::min(pr.box_max[a], 1e30));
  }
  int n = 0;
  const double d = mean_displacement(P_, grid_, pr.material, lo, hi, pr.axis, n);
  if (count) *count = n;
  return d;
}

template <int D>
double System<D>::box_length(int axis) const {
  auto wh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.walls);
  auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.box);
  return double(wh(bh(0).wall[axis][1]).p[axis]) - double(wh(bh(0).wall[axis][0]).p[axis]);
}

template <int D>
std::vector<double> System<D>::wall_loads() const {
  auto lh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.wall_load);
  std::vector<double> out(gp_.n_walls);
  for (int k = 0; k < gp_.n_walls; ++k) out[k] = lh(3 * k);
  return out;
}

template <int D>
double System<D>::box_probe(const ProbeSpec& pr) {
  double L[3] = {1, 1, 1};
  if (case_.dem.box.active)
    for (int a = 0; a < D; ++a) L[a] = box_length(a);
  double volume = D == 2 ? 1.0 : 1.0;  // 2D: per unit depth (disks are 1 m thick)
  for (int a = 0; a < D; ++a) volume *= L[a];
  switch (pr.type) {
    case ProbeType::BoxLength:
      return L[pr.axis];
    case ProbeType::WallStress: {
      auto bh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), gp_.box);
      double area = 1;
      for (int a = 0; a < D; ++a)
        if (a != pr.axis) area *= L[a];
      return wall_loads()[bh(0).wall[pr.axis][pr.side]] / area;  // compressive positive
    }
    case ProbeType::LoveWeber:
      return grain_tensors(G_, gp_).love_weber[pr.component] / volume;
    case ProbeType::Fabric: {
      const GrainTensors t = grain_tensors(G_, gp_);
      return t.contacts > 0 ? t.fabric[pr.component] / t.contacts : 0.0;
    }
    case ProbeType::Porosity:
      return 1 - grain_tensors(G_, gp_).solid_volume / volume;
    default:
      return 0;
  }
}

#define GEOSPH_PROBES(D)                                                       \
  template std::vector<double> System<D>::probe_values();                      \
  template double System<D>::probe_displacement(const ProbeSpec&, int*) const; \
  template double System<D>::box_length(int) const;                            \
  template std::vector<double> System<D>::wall_loads() const;                  \
  template double System<D>::box_probe(const ProbeSpec&);
GEOSPH_PROBES(2)
GEOSPH_PROBES(3)

}  // namespace geosph
