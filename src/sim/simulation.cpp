#include "sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

#include "boundary/adami_wall.hpp"
#include "boundary/wall_motion.hpp"
#include "coupling/interaction.hpp"
#include "coupling/porosity.hpp"
#include "diagnostics/probes.hpp"
#include "geometry/fill.hpp"
#include "integrate/predictor_corrector.hpp"
#include "neighbour/reorder.hpp"
#include "soil/soil_rates.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/tait_eos.hpp"
#include "sim/wall_motion_from_case.hpp"
#include "util/error.hpp"

namespace geosph {

namespace {
// Walls of a soil-only case have no fluid density: they store a volume dp^D all the same.
double wall_mass_density(const Case& c) { return c.soils.empty() ? 1000.0 : c.soils[0].density; }
}  // namespace

template <int D>
Simulation<D>::Simulation(const Case& c) : case_(c) {
  const double dp = c.dp, h = c.h_over_dp * dp, support = 2 * h;
  const int layers = int(std::ceil(support / dp - 1e-9));
  const HostParticles hp = fill_regions(c, layers);
  const int n = int(hp.size());
  double dpD = 1;
  for (int a = 0; a < D; ++a) dpD *= dp;

  // Gravity and the expected maximum speed sqrt(2 g H) set the default speed of sound.
  double gmag = 0;
  for (double g : c.gravity) gmag += g * g;
  gmag = std::sqrt(gmag);
  double zlo = std::numeric_limits<double>::max(), zhi = -zlo;
  for (int i = 0; i < n; ++i)
    if (hp.kind[i] != int(Kind::Wall)) {
      zlo = std::min(zlo, hp.x[i][D - 1]);
      zhi = std::max(zhi, hp.x[i][D - 1]);
    }
  const double H = zhi - zlo + dp;
  for (const auto& f : c.fluids) {
    double c0 = f.c0;
    if (c0 == 0) {
      if (gmag == 0)
        throw InputError(c.file + ": [materials." + f.name +
                         "] needs c0 when gravity is zero (no expected speed to derive it from)");
      c0 = 10 * std::sqrt(2 * gmag * H);
    }
    c0_.push_back(c0);
    c_fluid_ = std::max(c_fluid_, c0);
    visc_fluid_ = std::max(visc_fluid_, c.alpha * c0);
  }

  fluids_ = FluidTable("geosph::fluids", std::max<std::size_t>(c.fluids.size(), 1));
  auto fh = Kokkos::create_mirror_view(fluids_);
  for (std::size_t k = 0; k < c.fluids.size(); ++k) {
    const double rho0 = c.fluids[k].density, gam = c.fluids[k].gamma;
    const int gi = (gam == std::floor(gam) && gam >= 1 && gam <= 16) ? int(gam) : 0;
    fh(k) = FluidMaterial{Real(rho0), Real(c0_[k]), Real(gam), Real(c0_[k] * c0_[k] * rho0 / gam), gi};
  }
  Kokkos::deep_copy(fluids_, fh);
  soils_ = SoilTable("geosph::soils", std::max<std::size_t>(c.soils.size(), 1));
  auto sh = Kokkos::create_mirror_view(soils_);
  for (std::size_t k = 0; k < c.soils.size(); ++k) {
    const SoilSpec& s = c.soils[k];
    const double deg = math::pi / 180;
    const DruckerPragerFit fit = s.cone == "plane_strain" ? DruckerPragerFit::PlaneStrain
                                 : s.cone == "compression" ? DruckerPragerFit::Compression
                                 : s.cone == "extension"   ? DruckerPragerFit::Extension
                                                           : DruckerPragerFit::Inscribed;
    const ElasticModuli el = ElasticModuli::from_young(s.E, s.nu);
    if (c.initial_stress == InitialStress::Geostatic && !s.film)
      warn_geostatic_yield(s, DruckerPrager::make(0.0, s.phi * deg, s.psi * deg, fit));
    const double cp = std::sqrt((double(el.K) + 4.0 / 3.0 * double(el.G)) / s.density);
    c_soil_.push_back(cp);
    c_soil_max_ = std::max(c_soil_max_, cp);
    visc_soil_ = std::max(visc_soil_, s.alpha * cp);
    // as a carrier: the Darcy permeability given, from the hydraulic conductivity (with the pore
    // water's mu, rho and |g|, 9.81 when gravity is zero), or Kozeny-Carman's from d and n0
    double k_perm = s.permeability, ratio = 0;
    if (c.coupling.active) {
      const FluidSpec& w = c.fluids[c.coupling.water];
      if (k_perm == 0 && s.hydraulic_conductivity > 0)
        k_perm = s.hydraulic_conductivity * w.viscosity / (w.density * (gmag > 0 ? gmag : 9.81));
      if (k_perm == 0 && s.grain_diameter > 0)
        k_perm = std::pow(s.porosity, 3) * s.grain_diameter * s.grain_diameter / (150 * std::pow(1 - s.porosity, 2));
      ratio = s.saturable() ? w.density / s.grain_density : 0.0;
    }
    sh(k) = SoilMaterial{Real(s.density),    el, DruckerPrager::make(s.c, s.phi * deg, s.psi * deg, fit),
                         Real(cp),           Real(s.as_epsilon), Real(s.as_n), Real(s.alpha), Real(s.beta),
                         Real(s.grain_density), Real(s.grain_diameter), Real(k_perm), Real(ratio),
                         s.fixed ? 1 : 0};
  }
  Kokkos::deep_copy(soils_, sh);
  walls_ = WallTable("geosph::walls", std::max<std::size_t>(c.walls.size(), 1));
  auto wh = Kokkos::create_mirror_view(walls_);
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const WallSpec& w = c.walls[k];
    const WallSlip slip = w.slip == Slip::NoSlip     ? WallSlip::NoSlip
                          : w.slip == Slip::FreeSlip ? WallSlip::FreeSlip
                                                     : WallSlip::Friction;
    const double rho_ref = w.fluid >= 0 ? c.fluids[w.fluid].density : wall_mass_density(c);
    wh(k) = WallMaterial{slip, w.sieve ? -1 : w.fluid, Real(w.friction), Real(rho_ref), w.motion, w.sieve ? 1 : 0};
    prm_.friction_walls = prm_.friction_walls || slip == WallSlip::Friction;
    prm_.sieve_walls = prm_.sieve_walls || w.sieve;
  }
  Kokkos::deep_copy(walls_, wh);
  lean_walls_ = IntView("geosph::lean_walls", walls_.extent(0));
  auto lh = Kokkos::create_mirror_view(lean_walls_);
  for (std::size_t k = 0; k < lh.extent(0); ++k) lh(k) = wh(k).slip == WallSlip::NoSlip ? 1 : 0;
  Kokkos::deep_copy(lean_walls_, lh);
  motions_ = MotionTable("geosph::motions", c.motions.size());
  auto mh = Kokkos::create_mirror_view(motions_);
  for (std::size_t k = 0; k < c.motions.size(); ++k) mh(k) = wall_motion_from_case(c.motions[k]);
  Kokkos::deep_copy(motions_, mh);
  // Water in the pores carries rho~ = n rho_w: its sound speed there is c0 / sqrt(n)
  // (dp/drho~ = c0^2 / n), above the clear water's.
  if (c.coupling.active) {
    double n_min = 1;
    for (const auto& s : c.soils)
      if (s.saturable()) n_min = std::min(n_min, s.porosity);
    c_fluid_ = std::max(c_fluid_, c0_[c.coupling.water] / std::sqrt(n_min));
  }
  c_max_ = std::max(c_fluid_, c_soil_max_);
  visc_max_ = std::max(visc_fluid_, visc_soil_);
  multi_rate_ = c.coupling.multi_rate;

  // Domain and cells.
  {
    double lo[D], hi[D];
    bool per[D];
    for (int a = 0; a < D; ++a) {
      lo[a] = c.domain_min[a];
      hi[a] = c.domain_max[a];
      per[a] = c.periodic[a];
    }
    // The rows' cells are (support + skin) / reach wide and a periodic axis must hold 2 reach + 1
    // of them: a narrow periodic axis gets the skin that fits (none when even the support is tight).
    skin_ = c.neighbour_skin * support;
    for (int a = 0; a < D; ++a) {
      const int reach = CellGrid<D>::reach;
      const double fit = (hi[a] - lo[a]) * reach / (2 * reach + 1) * (1 - 1e-9) - support;
      if (per[a] && skin_ > fit) skin_ = fit > 0.02 * support ? fit : 0.0;
    }
    grid_ = make_cell_grid<D>(lo, hi, per, support, skin_);
    const double support_c = c.coupling.h_ratio * support;
    if (c.coupling.active) grid_c_ = make_cell_grid<D>(lo, hi, per, support_c);
    if (c.coupling.mixed) {
      grid_s_ = make_cell_grid<D>(lo, hi, per, support);
      if (c.coupling.active) grid_cs_ = make_cell_grid<D>(lo, hi, per, support_c);
    }
    const int reach = CellGrid<D>::reach;
    for (int a = 0; a < D; ++a)
      if (per[a] && (grid_.nc[a] < 2 * reach + 1 || (c.coupling.active && grid_c_.nc[a] < 2 * reach + 1)))
        throw InputError(c.file + ": [domain] periodic axis " + std::to_string(a) + " must be at least " +
                         std::to_string((2 * reach + 1) * (c.coupling.active ? support_c : support) / reach) +
                         " m long for this h" + (c.coupling.active ? " and [coupling] h_ratio" : ""));
    if (grid_.ncells < 0 || grid_.ncells > 200000000)
      throw InputError(c.file + ": [domain] is too large for dp (over 2e8 cells): shrink it or raise dp");
  }

  // Particles in storage order: walls, soil, fluid (fill_regions emits them so).
  int n_wall = 0, n_soil = 0;
  for (int i = 0; i < n; ++i) {
    n_wall += hp.kind[i] == int(Kind::Wall);
    n_soil += hp.kind[i] == int(Kind::Soil);
  }
  P_.allocate(n, !c.soils.empty(), c.coupling.mixed);
  P_.n = n;
  P_.n_wall = n_wall;
  P_.n_soil = n_soil;
  moving_made_ = n - n_wall;
  auto x = Kokkos::create_mirror_view(P_.x);
  auto m = Kokkos::create_mirror_view(P_.m);
  auto rho = Kokkos::create_mirror_view(P_.rho);
  auto p = Kokkos::create_mirror_view(P_.p);
  auto mat = Kokkos::create_mirror_view(P_.mat);
  auto kind = Kokkos::create_mirror_view(P_.kind);
  // A fluid region's hydrostatic pressure counts depth from its own top in the particle's lattice
  // column (a sloping water table, as under a sloping ground surface, keeps its slope; a flat top
  // is one level). Columns are counted from the region's lowest corner (set_initial_stress says why).
  std::vector<std::array<double, 2>> corner(c.regions.size(), {1e300, 1e300});
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < D - 1; ++a) corner[hp.region[i]][a] = std::min(corner[hp.region[i]][a], double(hp.x[i][a]));
  auto column_of = [&](int i) {
    const auto& o = corner[hp.region[i]];
    return std::array<long long, 3>{hp.region[i], std::llround((hp.x[i][0] - o[0]) / dp),
                                    D == 3 ? std::llround((hp.x[i][1] - o[1]) / dp) : 0};
  };
  std::map<std::array<long long, 3>, double> surface;
  for (int i = 0; i < n; ++i) {
    if (hp.kind[i] != int(Kind::Fluid)) continue;
    const double top = hp.x[i][D - 1] + 0.5 * dp;
    auto it = surface.emplace(column_of(i), top).first;
    it->second = std::max(it->second, top);
  }
  const double wall_rho = wall_mass_density(c);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) {
      x(i, a) = Real(hp.x[i][a]);
      if (hp.x[i][a] < c.domain_min[a] || hp.x[i][a] > c.domain_max[a]) {
        std::ostringstream s;
        s << c.file << ": a particle of [geometry." << c.regions[hp.region[i]].name
          << "] lies outside [domain] on axis " << a << " (at " << hp.x[i][a] << ")";
        throw InputError(s.str());
      }
    }
    kind(i) = hp.kind[i];
    mat(i) = hp.material[i];
    p(i) = 0;
    if (hp.kind[i] == int(Kind::Soil)) {
      const double rs = c.soils[hp.material[i]].density;
      m(i) = Real(rs * dpD);
      rho(i) = Real(rs);
      continue;
    }
    const bool wall = hp.kind[i] == int(Kind::Wall);
    const int fl = wall ? c.walls[hp.material[i]].fluid : hp.material[i];
    if (fl < 0) {  // a wall with no fluid
      m(i) = Real(wall_rho * dpD);
      rho(i) = Real(wall_rho);
      continue;
    }
    const FluidMaterial f = fh(fl);
    m(i) = Real(c.fluids[fl].density * dpD);
    double pi = 0;
    if (!wall && c.regions[hp.region[i]].hydrostatic)
      pi = c.fluids[fl].density * (-c.gravity[D - 1]) * (surface[column_of(i)] - hp.x[i][D - 1]);
    p(i) = Real(std::max(0.0, pi));
    rho(i) = tait_density(f, p(i));
  }
  Kokkos::deep_copy(P_.x, x);
  Kokkos::deep_copy(P_.m, m);
  Kokkos::deep_copy(P_.rho, rho);
  Kokkos::deep_copy(P_.p, p);
  Kokkos::deep_copy(P_.mat, mat);
  Kokkos::deep_copy(P_.kind, kind);
  if (P_.coupling_fields) Kokkos::deep_copy(P_.porosity, Real(1));
  if (P_.soil_fields) {
    Kokkos::deep_copy(P_.X, P_.x);
    Kokkos::deep_copy(P_.friction_load, Real(-1));  // no wall load yet (soil/soil_rates.cpp)
    set_initial_stress(hp);
  }

  prm_.kernel = SmoothingKernel<D>::make(
      c.kernel == "cubic_spline" ? KernelType::CubicSpline : KernelType::WendlandC2, Real(h));
  for (int a = 0; a < D; ++a) prm_.gravity[a] = Real(c.gravity[a]);
  prm_.alpha = Real(c.alpha);
  prm_.beta = Real(c.beta);
  prm_.eta2 = Real(0.01 * h * h);
  prm_.diffusion = c.diffusion == "none"      ? DensityDiffusion::None
                   : c.diffusion == "molteni" ? DensityDiffusion::Molteni
                                              : DensityDiffusion::Fourtakas;
  prm_.delta = Real(c.delta);
  prm_.dp = Real(dp);
  prm_.W_dp = prm_.kernel.W(Real(dp));
  prm_.gradient_correction = c.gradient_correction;
  if (c.coupling.active) {
    cp_.porosity_kernel = SmoothingKernel<D>::make(
        c.kernel == "cubic_spline" ? KernelType::CubicSpline : KernelType::WendlandC2, Real(c.coupling.h_ratio * h));
    cp_.kernel = prm_.kernel;
    cp_.gravity = prm_.gravity;
    cp_.model = c.coupling.model == CouplingModel::Seed003Eq8 ? InteractionModel::Seed003Eq8 : InteractionModel::Mixture;
    cp_.drag = c.coupling.drag == DragLaw::Darcy          ? DragModel::Darcy
               : c.coupling.drag == DragLaw::KozenyCarman ? DragModel::KozenyCarman
               : c.coupling.drag == DragLaw::Ergun        ? DragModel::Ergun
                                                          : DragModel::DiFelice;
    cp_.stepping = c.coupling.integration == DragIntegration::Explicit   ? DragStepping::Explicit
                   : c.coupling.integration == DragIntegration::Implicit ? DragStepping::Implicit
                                                                         : DragStepping::Auto;
    cp_.corrected_gradient = c.coupling.pressure_gradient == PressureGradient::Corrected;
    cp_.min_porosity = Real(c.coupling.min_porosity);
    cp_.mu = Real(c.fluids[c.coupling.water].viscosity);
    cp_.rho_w = Real(c.fluids[c.coupling.water].density);
  }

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
      throw InputError(c.file + ": [probes." + pr.name + "] selects no soil particle (its min, max and material)");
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

// The geostatic state sigma_h = K0 sigma_v against the cohesionless part of the yield cone: outside
// it (f > 0 for a unit sigma_v) the soil starts at yield wherever its cohesion does not hold it
// (nu = 0.3 gives K0 = 0.43, outside the plane-strain cone of phi = 30 deg). Said once, at set-up.
template <int D>
void Simulation<D>::warn_geostatic_yield(const SoilSpec& s, const DruckerPrager& cone) {
  auto f = [&](double K0) {
    SymTensor t{Real(-K0), Real(-K0), Real(-K0), 0, 0, 0};
    (D == 2 ? t.yy : t.zz) = Real(-1);
    return double(cone.yield(t));
  };
  const double K0 = s.K0 > 0 ? s.K0 : s.nu / (1 - s.nu);
  if (!(f(K0) > 1e-9) || !(f(1.0) < 0)) return;
  double lo = K0, hi = 1.0;  // f falls as K0 rises to 1 (isotropic): the smallest K0 inside
  for (int k = 0; k < 60; ++k) (f(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  std::ostringstream w;
  w.precision(3);
  w << "[materials." << s.name << "]: the geostatic K0 = " << K0 << (s.K0 > 0 ? "" : " (nu / (1 - nu))")
    << " lies outside its Drucker-Prager cone (phi = " << s.phi << " deg, " << s.cone
    << "): the soil starts at yield where its cohesion does not hold it; K0 >= " << hi
    << " starts inside (Jaky's 1 - sin(phi) = " << 1 - std::sin(s.phi * math::pi / 180) << ")";
  warnings_.push_back(w.str());
}

// Geostatic stress: sigma_v = -(g rho dz summed over the soil above, in the particle's lattice
// column, plus half its own row), sigma_h = K0 sigma_v on every horizontal axis (plane strain's
// zz included: elastic confinement gives sigma_zz = nu (sigma_xx + sigma_yy) = K0 sigma_v).
// Columns hold several materials, so layered soil gets the weight of every layer above it.
template <int D>
void Simulation<D>::set_initial_stress(const HostParticles& hp) {
  if (case_.initial_stress != InitialStress::Geostatic) return;  // zero stress
  const double dp = case_.dp, g = -case_.gravity[D - 1];
  // Columns are counted from the soil's lowest corner: lattice particles sit at x0 + k dp, so
  // (x - x0) / dp is near a whole number. Rounding x / dp itself did not work: particles sit at
  // (k + 1/2) dp from the origin, and rounding a half-integer in floating point merged some
  // neighbouring columns (their particles then carried about twice the weight above them).
  double x0[2] = {1e300, 1e300};
  for (int i = 0; i < int(hp.size()); ++i)
    if (hp.kind[i] == int(Kind::Soil))
      for (int a = 0; a < D - 1; ++a) x0[a] = std::min(x0[a], double(hp.x[i][a]));
  std::map<std::array<long long, 2>, std::vector<int>> columns;
  for (int i = 0; i < int(hp.size()); ++i) {
    if (hp.kind[i] != int(Kind::Soil)) continue;
    std::array<long long, 2> key{std::llround((hp.x[i][0] - x0[0]) / dp),
                                 D == 3 ? std::llround((hp.x[i][1] - x0[1]) / dp) : 0};
    columns[key].push_back(i);
  }
  // Under water (a coupled case: below the highest water particle of the column) the effective
  // stress carries the buoyant weight rho (1 - rho_w / rho_g) g per unit depth.
  std::map<std::array<long long, 2>, double> water_top;
  if (case_.coupling.active)
    for (int i = 0; i < int(hp.size()); ++i) {
      if (hp.kind[i] != int(Kind::Fluid)) continue;
      std::array<long long, 2> key{std::llround((hp.x[i][0] - x0[0]) / dp),
                                   D == 3 ? std::llround((hp.x[i][1] - x0[1]) / dp) : 0};
      auto it = water_top.find(key);
      const double top = hp.x[i][D - 1] + 0.5 * dp;
      if (it == water_top.end()) water_top[key] = top;
      else it->second = std::max(it->second, top);
    }
  const double rho_w = case_.coupling.active ? case_.fluids[case_.coupling.water].density : 0.0;
  auto sigma = Kokkos::create_mirror_view(P_.sigma);
  Kokkos::deep_copy(sigma, Real(0));
  for (auto& col : columns) {
    auto& ids = col.second;
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return hp.x[a][D - 1] > hp.x[b][D - 1]; });
    const auto top = water_top.find(col.first);
    double above = 0;  // weight per unit area of the rows above
    for (int i : ids) {
      const SoilSpec& s = case_.soils[hp.material[i]];
      const bool submerged = top != water_top.end() && hp.x[i][D - 1] < top->second && s.saturable();
      const double own = s.density * (submerged ? 1 - rho_w / s.grain_density : 1.0) * g * dp;
      const double sv = -(above + 0.5 * own);
      above += own;
      const double K0 = s.K0 > 0 ? s.K0 : s.nu / (1 - s.nu);
      for (int a = 0; a < 3; ++a) sigma(i, a) = Real(K0 * sv);  // xx, yy, zz
      sigma(i, D - 1) = Real(sv);
    }
  }
  Kokkos::deep_copy(P_.sigma, sigma);
}

template <int D>
void Simulation<D>::set_time(double t) {
  // gravity ramp: g grows linearly to its value over ramp_time, damped until damping_until
  if (case_.initial_stress == InitialStress::GravityRamp) {
    const double f = std::min(1.0, t / case_.ramp_time);
    for (int a = 0; a < D; ++a) prm_.gravity[a] = Real(f * case_.gravity[a]);
    prm_.damping = Real(t < case_.damping_until ? case_.damping : 0.0);
  } else if (case_.initial_stress == InitialStress::Geostatic) {  // settling, when asked
    prm_.damping = Real(t < case_.damping_until ? case_.damping : 0.0);
  }
}

template <int D>
void Simulation<D>::evaluate_forces(double t) {
  set_time(t);
  // The passes of one force evaluation, in order. Each model's pass writes its own particles'
  // rates; later passes add to the accelerations (never overwrite), so the friction cap at soil
  // walls, last, caps the sum of every force on the soil.
  if (!hold_neighbours_) update_neighbours();
  if (coupled()) {  // porosity first: the water's pressure and the walls' extrapolation use it
    build_coupling_grids();
    compute_porosity(P_, grid_c_, grid_cs_, soils_, fluids_, walls_, cp_);
  }
  extrapolate_wall_state(P_, grid_, fluids_, walls_, soils_, prm_);
  compute_artificial_stress(P_, soils_);
  compute_fluid_rates(P_, grid_, fluids_, walls_, prm_, fluid_scratch_);
  compute_soil_rates(P_, grid_, soils_, walls_, prm_, soil_scratch_);
  if (coupled()) {
    cp_.dt = prm_.dt;
    compute_interaction(P_, grid_, grid_s_, soils_, walls_, cp_);
  }
  apply_soil_wall_friction(P_, grid_, walls_, prm_);
}

template <int D>
void Simulation<D>::update_neighbours() {
  if (skin_ <= 0) {
    build_cell_list(grid_, P_.x, P_.n);
    return;
  }
  if (rows_stale_ || grid_.rows != P_.n || rows_outrun()) {
    Kokkos::deep_copy(P_.x_list, P_.x);
    build_verlet_rows(grid_, P_.x_list, P_.x, P_.n, row_floor());
    rows_stale_ = false;
    ++row_builds_;
  }
  grid_.xl = P_.x;
}

// Whether a particle may have moved half the skin since the rows were built. Without moving walls
// this comes from the last step scan (its largest displacement, at the end of the step), plus the
// predictor's half step at the largest speed: no pass of its own. Moving walls follow their
// prescription, not that half step: their case measures the displacement itself.
template <int D>
bool Simulation<D>::rows_outrun() const {
  const Real half = Real(0.5 * skin_);
  if (motions_.extent(0) > 0) return max_displacement2(grid_, P_.x, P_.x_list, P_.n) >= half * half;
  return scan_.moved_max + Real(0.5) * prm_.dt * scan_.v_max >= half;
}

// The coupling passes' cell lists: every particle at the porosity support, and walls and soil
// only (the first soil_end particles) at the porosity and the SPH supports.
template <int D>
void Simulation<D>::build_coupling_grids() {
  build_cell_list(grid_c_, P_.x, P_.n);
  build_cell_list(grid_cs_, P_.x, P_.soil_end());
  build_cell_list(grid_s_, P_.x, P_.soil_end());
}

// A soil sub-step's force evaluation: the soil's own passes over a grid of walls and soil only,
// the coupling force held at the outer step's (porosity and wetness held too).
template <int D>
void Simulation<D>::evaluate_soil_forces(double t) {
  set_time(t);
  build_cell_list(grid_s_, P_.x, P_.soil_end());  // storage order: walls, then soil
  extrapolate_wall_state(P_, grid_s_, fluids_, walls_, soils_, prm_, true);
  compute_artificial_stress(P_, soils_);
  compute_soil_rates(P_, grid_s_, soils_, walls_, prm_, soil_scratch_);
  add_held_coupling_force(P_, soils_);
  apply_soil_wall_friction(P_, grid_s_, walls_, prm_);
}

// Water placed in the soil (a water region overlapping a soil region) fills its pores: with the
// porosity n of the initial skeleton, its superficial density is n rho_w(p) at its hydrostatic
// pressure, its mass n rho_w(p) dp^D, so the volume it stands for stays dp^D. Water away from soil
// has n = 1 and keeps its state bit for bit.
template <int D>
void Simulation<D>::fill_pores() {
  if (!coupled() || P_.fluid_end() <= P_.fluid_begin()) return;
  build_coupling_grids();
  compute_porosity(P_, grid_c_, grid_cs_, soils_, fluids_, walls_, cp_);
  fill_pores_with_water(P_, Real(std::pow(case_.dp, D)));
}

template <int D>
void Simulation<D>::initialise() {
  move_walls(P_, walls_, motions_, time_, time_, true);  // the walls' velocity and acceleration at t = 0
  build_cell_list(grid_, P_.x, P_.n);
  reorder_by_cell(P_, grid_, reorder_scratch_);
  rows_stale_ = true;
  fill_pores();
  update_fluid_pressure(P_, fluids_);
  evaluate_forces(time_);
  check_state();
}

template <int D>
void Simulation<D>::advance(double dt) {
  if (case_.reorder_every > 0 && step_ > 0 && step_ % case_.reorder_every == 0) {
    build_cell_list(grid_, P_.x, P_.n);  // cells of the current state, so restarts reorder alike
    reorder_by_cell(P_, grid_, reorder_scratch_);
    rows_stale_ = true;
  }
  prm_.dt = Real(dt);
  if (!multi_rate_) {
    predict(P_, grid_, fluids_, soils_, Real(dt));
    move_walls(P_, walls_, motions_, time_, time_ + 0.5 * dt, true);
    evaluate_forces(time_ + 0.5 * dt);
    correct(P_, grid_, fluids_, soils_, Real(dt));
  } else {
    // Multi-rate: the water takes the outer step (its midpoint sees the soil at the step's
    // start), then the soil takes k sub-steps of dt / k with the coupling force held, so both
    // phases receive opposite impulses over dt.
    hold_soil_start(P_);
    predict(P_, grid_, fluids_, soils_, Real(dt), Phases::Fluid);
    move_walls(P_, walls_, motions_, time_, time_ + 0.5 * dt, true);
    evaluate_forces(time_ + 0.5 * dt);
    correct(P_, grid_, fluids_, soils_, Real(dt), Phases::Fluid);
    const int k = soil_substeps(dt);
    const double ds = dt / k;
    prm_.dt = Real(ds);
    for (int s = 0; s < k; ++s) {
      const double t0 = time_ + s * ds;
      predict(P_, grid_, fluids_, soils_, Real(ds), Phases::Soil);
      move_walls(P_, walls_, motions_, time_, t0 + 0.5 * ds, false);
      evaluate_soil_forces(t0 + 0.5 * ds);
      correct(P_, grid_, fluids_, soils_, Real(ds), Phases::Soil);
    }
    last_substeps_ = k;
  }
  move_walls(P_, walls_, motions_, time_, time_ + dt, false);
  time_ += dt;
  ++step_;
  check_state();
}

template <int D>
double Simulation<D>::stable_dt(double c, double visc) const {
  const double h = prm_.kernel.h;
  double dt = case_.cfl * h / (c + scan_.v_max);                          // acoustic / elastic CFL
  if (scan_.a_max > 0) dt = std::min(dt, case_.cfl * std::sqrt(h / scan_.a_max));  // force
  // viscous: 0.125 h^2 / nu with the artificial viscosity's nu = alpha h c / (2 (D + 2))
  if (visc > 0) dt = std::min(dt, 0.125 * h * h / (visc * h / (2 * (D + 2))));
  if (case_.dt_max > 0) dt = std::min(dt, case_.dt_max);
  return dt;
}

template <int D>
double Simulation<D>::next_dt() const {
  return multi_rate_ ? stable_dt(c_fluid_, visc_fluid_) : stable_dt(c_max_, visc_max_);
}

template <int D>
int Simulation<D>::soil_substeps(double dt) const {
  if (!multi_rate_) return 1;
  const double ds = stable_dt(c_soil_max_, visc_soil_);
  return std::max(1, int(std::ceil(dt / ds * (1 - 1e-12))));
}

template <int D>
std::vector<EscapedParticle> Simulation<D>::take_escaped() {
  std::vector<EscapedParticle> out;
  out.swap(escaped_log_);
  return out;
}

template <int D>
bool Simulation<D>::remove_escaped() {
  IntView flag("geosph::escaped_flag", P_.n);  // rare event: allocated only when a particle is out
  const int k = flag_escaped(P_, grid_, flag);
  if (k == 0) return false;
  auto fh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), flag);
  auto xh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.x);
  auto vh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.v);
  auto rh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.rho);
  EscapedParticle last;
  for (int i = 0; i < P_.n; ++i) {
    if (!fh(i)) continue;
    EscapedParticle e;
    e.time = time_;
    e.kind = i < P_.soil_end() ? Kind::Soil : Kind::Fluid;
    for (int a = 0; a < D; ++a) {
      e.x[a] = xh(i, a);
      e.v[a] = vh(i, a);
    }
    e.rho = rh(i);
    escaped_log_.push_back(e);
    last = e;
  }
  const int soil_removed = remove_particles(P_, flag);
  rows_stale_ = true;
  escaped_soil_ += soil_removed;
  escaped_fluid_ += k - soil_removed;
  const int total = escaped_soil_ + escaped_fluid_;
  if (total > case_.max_escaped_fraction * moving_made_) {
    std::ostringstream s;
    s << "step " << step_ << " (t = " << time_ << " s): " << total << " soil and fluid particles have left the domain ("
      << escaped_soil_ << " soil, " << escaped_fluid_ << " fluid), more than [domain] max_escaped_fraction = "
      << case_.max_escaped_fraction << " of the " << moving_made_ << " the case made; the last "
      << (last.kind == Kind::Soil ? "soil" : "fluid") << " one at x = (";
    for (int a = 0; a < D; ++a) s << (a ? ", " : "") << last.x[a];
    s << "), v = (";
    for (int a = 0; a < D; ++a) s << (a ? ", " : "") << last.v[a];
    s << "), rho = " << last.rho << ". A leak through a wall, or a domain too small.";
    throw RunError(s.str());
  }
  return true;
}

template <int D>
void Simulation<D>::check_state() {
  scan_ = scan_particles(P_, grid_, motions_.extent(0) > 0);
  if (scan_.bad < 0) return;
  if (case_.remove_escaped && scan_.bad >= P_.soil_begin() && remove_escaped()) {
    scan_ = scan_particles(P_, grid_, motions_.extent(0) > 0);  // speeds without the removed
    if (scan_.bad < 0) return;
  }
  const int i = scan_.bad;
  auto xi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P_.x, i, Kokkos::ALL));
  auto vi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P_.v, i, Kokkos::ALL));
  auto ri = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P_.rho, i));
  std::ostringstream s;
  s << "step " << step_ << " (t = " << time_ << " s): "
    << (i < P_.n_wall ? "wall" : i < P_.soil_end() ? "soil" : "fluid")
    << " particle " << i << " went bad: x = (";
  for (int a = 0; a < D; ++a) s << (a ? ", " : "") << xi(a);
  s << "), v = (";
  for (int a = 0; a < D; ++a) s << (a ? ", " : "") << vi(a);
  s << "), rho = " << ri() << ". ";
  bool finite = std::isfinite(double(ri()));
  for (int a = 0; a < D; ++a) finite = finite && std::isfinite(double(xi(a))) && std::isfinite(double(vi(a)));
  finite = finite && double(ri()) > 0;
  s << (finite ? (i < P_.n_wall ? "A moving wall left the domain: enlarge [domain] to hold its path."
                                : "It left the domain (a leak through a wall, or a domain too small; [domain] escaped = \"remove\" removes such particles).")
               : "Its state is not finite or its density not positive (an unstable time step: lower sph.cfl?).");
  throw RunError(s.str());
}

template <int D>
double Simulation<D>::probe_displacement(const ProbeSpec& pr, int* count) const {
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
std::vector<double> Simulation<D>::probe_values() {
  bool needs_grid = probe_points_.extent(0) > 0 || stress_points_.extent(0) > 0;
  for (const auto& pr : case_.probes)
    needs_grid = needs_grid || pr.min_fill > 0 || pr.min_thickness > 0 || pr.type == ProbeType::Gauge;
  // once for every probe: the last list was built at the predicted positions
  if (needs_grid) build_cell_list(grid_, P_.x, P_.n);
  if (probe_points_.extent(0) > 0 || stress_points_.extent(0) > 0) {
    probe_pressure(P_, grid_, prm_.kernel, probe_points_, probe_out_);
    if (P_.soil_fields) probe_stress(P_, grid_, prm_.kernel, stress_points_, stress_components_, stress_out_);
  }
  auto ph = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe_out_);
  auto sh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stress_out_);
  std::vector<double> out;
  int kp = 0, ks = 0, k = 0;
  for (const auto& pr : case_.probes) {
    const double across = probe_across_[k++];
    const int b = pr.soil ? P_.soil_begin() : P_.fluid_begin(), e = pr.soil ? P_.soil_end() : P_.fluid_end();
    switch (pr.type) {
      case ProbeType::Pressure: out.push_back(ph(kp++)); break;
      case ProbeType::Stress: out.push_back(sh(ks++)); break;
      case ProbeType::Front:
        if (pr.min_thickness > 0) {
          out.push_back(deposit_front(P_, grid_, pr.axis, Real(pr.min_thickness), Real(pr.window), Real(across)));
        } else if (pr.min_fill > 0) {
          out.push_back(max_coordinate_bulk(P_, grid_, prm_.kernel, pr.axis, Real(pr.min_fill)));
        } else {
          out.push_back(max_coordinate(P_, b, e, pr.axis));
        }
        break;
      case ProbeType::KineticEnergy:
        if (pr.min_fill > 0) {
          out.push_back(kinetic_energy_bulk(P_, grid_, prm_.kernel, Real(pr.min_fill)));
        } else {
          out.push_back(kinetic_energy(P_, b, e));
        }
        break;
      case ProbeType::Volume: out.push_back(particle_volume(P_, b, e)); break;
      case ProbeType::Displacement: out.push_back(probe_displacement(pr, nullptr)); break;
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
      default: out.push_back(0.0); break;  // grain probes: the parser keeps them out of SPH cases
    }
  }
  return out;
}

namespace {

// Device field <-> snapshot vector (vectors as N x 3, z = 0 in 2D).
template <int D>
void to_host(const VectorView<D>& v, int n, std::vector<Real>& out) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  out.assign(3 * std::size_t(n), Real(0));
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) out[3 * i + d] = h(i, d);
}
// Tensors: storage order xx yy zz xy xz yz -> XDMF Tensor6 order xx xy xz yy yz zz.
constexpr int tensor6_order[6] = {0, 3, 4, 1, 5, 2};
void to_host(const TensorView& v, int n, std::vector<Real>& out) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  out.assign(6 * std::size_t(n), Real(0));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) out[6 * i + k] = h(i, tensor6_order[k]);
}
void from_host(const std::vector<Real>& in, int n, const TensorView& v) {
  auto h = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) h(i, tensor6_order[k]) = in[6 * i + k];
  Kokkos::deep_copy(v, h);
}
template <class T>
void to_host(const Kokkos::View<T*>& v, int n, std::vector<T>& out) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  out.assign(h.data(), h.data() + n);
}
template <int D>
void from_host(const std::vector<Real>& in, int n, const VectorView<D>& v) {
  auto h = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) h(i, d) = in[3 * i + d];
  Kokkos::deep_copy(v, h);
}
template <class T>
void from_host(const std::vector<T>& in, int n, const Kokkos::View<T*>& v) {
  auto h = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i) h(i) = in[i];
  Kokkos::deep_copy(v, h);
}

}  // namespace

template <int D>
SnapshotData Simulation<D>::capture(int index) const {
  SnapshotData s;
  s.dimension = D;
  s.time = time_;
  s.step = step_;
  s.index = index;
  s.escaped_soil = escaped_soil_;
  s.escaped_fluid = escaped_fluid_;
  const int n = P_.n;
  P_.for_each_field([&](const char*, const auto& view, FieldIo io) {
    if (!io.dataset) return;
    SnapshotField f;
    f.name = io.dataset;
    f.shown = io.shown;
    using V = std::decay_t<decltype(view)>;
    f.integer = std::is_same<typename V::value_type, int>::value;
    f.cols = V::rank == 1 ? 1 : (V::rank == 2 && view.extent(1) == 6 ? 6 : 3);
    if constexpr (std::is_same<typename V::value_type, int>::value) to_host(view, n, f.ints);
    else to_host(view, n, f.real);
    s.fields.push_back(std::move(f));
  });
  if (P_.soil_fields) {  // displacement from the reference position (soil; 0 elsewhere), not read back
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
  return s;
}

template <int D>
void Simulation<D>::restore(const SnapshotData& s) {
  if (s.dimension != D)
    throw InputError("snapshot is " + std::to_string(s.dimension) + "D but the case is " +
                     std::to_string(D) + "D");
  const long escaped = long(s.escaped_soil) + s.escaped_fluid;
  if (s.escaped_soil < 0 || s.escaped_fluid < 0 || long(s.size()) + escaped != P_.n)
    throw InputError("snapshot holds " + std::to_string(s.size()) + " particles (and " + std::to_string(escaped) +
                     " removed for leaving the domain) but the case makes " + std::to_string(P_.n) +
                     " (same case, same dp?)");
  const int n = int(s.size());
  int n_wall = 0, n_soil = 0;
  for (int i = 0; i < n; ++i) {
    n_wall += s.kind()[i] == int(Kind::Wall);
    n_soil += s.kind()[i] == int(Kind::Soil);
  }
  if (n_wall != P_.n_wall) throw InputError("snapshot's wall particle count differs from the case's");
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
                     " the porosity but the case " + (P_.coupling_fields ? "couples" : "does not couple") +
                     " soil and water");
  P_.for_each_field([&](const char*, auto& view, FieldIo io) {
    if (!io.dataset) return;
    const SnapshotField* f = s.find(io.dataset);
    if (!f && io.optional) return;
    if (!f) throw InputError(std::string("the snapshot lacks the dataset '") + io.dataset + "' this case restarts from");
    if constexpr (std::is_same<typename std::decay_t<decltype(view)>::value_type, int>::value) {
      from_host(f->ints, n, view);
    } else {
      from_host(f->real, n, view);
    }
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

template class Simulation<2>;
template class Simulation<3>;

}  // namespace geosph
