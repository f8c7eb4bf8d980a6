// Construction of a System: the set-up jobs in order (each in its own file; system.hpp lists
// them), and what a run reports about the system.
#include "sim/system.hpp"

#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace geosph {

template <int D>
System<D>::System(const Case& c) : case_(c) {
  // A case holds grains or SPH particles until SPH-DEM coupling (the case parser says so).
  has_grains_ = c.dem.active;
  has_sph_ = !has_grains_;
  if (has_sph_) {
    const double dp = c.dp, h = c.h_over_dp * dp, support = 2 * h;
    const HostParticles hp = fill_regions(c, int(std::ceil(support / dp - 1e-9)));
    build_sph_tables(hp);
    build_sph_grids();
    fill_particles(hp);
    set_up_probes(hp);
  }
  if (has_grains_) {
    double rmin = 1e300, rmax = 0;
    seed_grains(&rmin, &rmax);
    build_grain_tables(rmin, rmax);
    build_grain_grid(rmax);
  }
}

template <int D>
std::string System<D>::describe(const std::string& out_dir) const {
  std::ostringstream o;
  o << case_.file << ": " << D << "D, ";
  if (has_sph_)
    o << particles() << " particles (wall " << walls() << ", soil " << soil() << ", fluid "
      << fluid() << "), h = " << smoothing_length() << " m, c0 = " << sound_speed() << " m/s, ";
  if (has_grains_)
    o << G_.n << " grains, dt = " << grain_dt_ << " s (" << grain_dt_ / grain_t_crit_
      << " x the Rayleigh time), skin " << grain_skin_ << " m, ";
  o << Kokkos::DefaultExecutionSpace().concurrency() << " " << Kokkos::DefaultExecutionSpace::name()
    << " thread(s); output in " << out_dir;
  return o.str();
}

template <int D>
void System<D>::add_derived(DerivedValues& d) const {
  if (has_sph_) {
    d.add("smoothing_length", smoothing_length());
    d.add("sound_speed", fluid_sound_speeds());
    if (!case_.soils.empty()) {
      d.add("soil_p_wave_speed", soil_wave_speeds());
      d.add("soil_particles", (long long)soil());
    }
    d.add("particles", (long long)particles());
    d.add("wall_particles", (long long)walls());
    d.add("fluid_particles", (long long)fluid());
  }
  if (has_grains_) {
    d.add("grains", (long long)G_.n);
    d.add("time_step", grain_dt_);
    d.add("rayleigh_time", grain_t_crit_);
    d.add("skin", grain_skin_);
  }
}

template <int D>
std::string System<D>::summary_json() const {
  std::ostringstream j;
  j.precision(10);
  if (has_sph_)
    j << "  \"particles_by_kind\": {\"wall\": " << walls() << ", \"soil\": " << soil()
      << ", \"fluid\": " << fluid() << "},\n"
      << "  \"escaped\": {\"soil\": " << escaped_soil() << ", \"fluid\": " << escaped_fluid()
      << "},\n"
      << "  \"neighbour_row_builds\": " << neighbour_row_builds() << ",\n";
  if (has_grains_)
    j << "  \"grains\": " << G_.n << ",\n"
      << "  \"time_step\": " << grain_dt_ << ",\n"
      << "  \"neighbour_table_builds\": " << grain_builds_ << ",\n";
  return j.str();
}

template <int D>
void System<D>::set_up_probes(const HostParticles& hp) {
  const Case& c = case_;
  const double dp = c.dp;
  // Thickness fronts measure per unit width across the flow: 1 in 2D (plane strain, per unit
  // depth), in 3D the soil's initial extent along the other horizontal axis (one dp added for
  // the half spacing each particle stands for on either side).
  for (const auto& pr : c.probes) {
    double across = 1;
    if (D == 3 && pr.min_thickness > 0) {
      const int b = 1 - pr.axis;  // the other horizontal axis (up is D - 1)
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (std::size_t i = 0; i < hp.kind.size(); ++i)
        if (hp.kind[i] == int(Kind::Soil)) {
          lo = std::min(lo, double(hp.x[i][b]));
          hi = std::max(hi, double(hp.x[i][b]));
        }
      across = hi >= lo ? hi - lo + dp : 1;
    }
    probe_across_.push_back(across);
  }

  for (const auto& pr : c.probes) {
    int selected = 0;
    if (pr.type == ProbeType::Displacement) probe_displacement(pr, &selected);
    if (pr.type == ProbeType::Displacement && selected == 0)
      throw InputError(c.file + ": [probes." + pr.name +
                       "] selects no soil particle (its min, max and material)");
  }

  int npressure = 0, nstress = 0;
  for (const auto& pr : c.probes) {
    npressure += pr.type == ProbeType::Pressure;
    nstress += pr.type == ProbeType::Stress;
  }
  probe_points_ = VectorView<D>("geosph::probe_points", npressure);
  probe_out_ = ScalarView("geosph::probe_out", npressure);
  stress_points_ = VectorView<D>("geosph::stress_points", nstress);
  stress_components_ = IntView("geosph::stress_components", nstress);
  stress_out_ = ScalarView("geosph::stress_out", nstress);
  auto pp = Kokkos::create_mirror_view(probe_points_);
  auto sp = Kokkos::create_mirror_view(stress_points_);
  auto sc = Kokkos::create_mirror_view(stress_components_);
  int kp = 0, ks = 0;
  for (const auto& pr : c.probes)
    if (pr.type == ProbeType::Pressure) {
      for (int a = 0; a < D; ++a) pp(kp, a) = Real(pr.point[a]);
      ++kp;
    } else if (pr.type == ProbeType::Stress) {
      for (int a = 0; a < D; ++a) sp(ks, a) = Real(pr.point[a]);
      sc(ks++) = pr.component;
    }
  Kokkos::deep_copy(probe_points_, pp);
  Kokkos::deep_copy(stress_points_, sp);
  Kokkos::deep_copy(stress_components_, sc);
}

template class System<2>;
template class System<3>;

}  // namespace geosph
