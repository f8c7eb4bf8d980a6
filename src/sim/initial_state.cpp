// Set-up: the state at t = 0. SPH particles in storage order (walls, soil, fluid) with their
// masses, densities and the water's hydrostatic pressure; the soil's geostatic stress; grains
// from their packing with mass, inertia and id.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "dem/packing.hpp"
#include "sim/system.hpp"
#include "sph/tait_eos.hpp"
#include "util/error.hpp"

namespace geosph {

template <int D>
void System<D>::fill_particles(const HostParticles& hp) {
  const Case& c = case_;
  const double dp = c.dp;
  const int n = int(hp.size());
  double dpD = 1;
  for (int a = 0; a < D; ++a) dpD *= dp;
  const auto fh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fluids_);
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
  // is one level). Columns are counted from the region's lowest corner (set_initial_stress says
  // why).
  std::vector<std::array<double, 2>> corner(c.regions.size(), {1e300, 1e300});
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < D - 1; ++a)
      corner[hp.region[i]][a] = std::min(corner[hp.region[i]][a], double(hp.x[i][a]));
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
}

template <int D>
void System<D>::warn_geostatic_yield(const SoilSpec& s, const DruckerPrager& cone) {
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
  w << "[materials." << s.name << "]: the geostatic K0 = " << K0
    << (s.K0 > 0 ? "" : " (nu / (1 - nu))")
    << " lies outside its Drucker-Prager cone (phi = " << s.phi << " deg, " << cone_name(s.cone)
    << "): the soil starts at yield where its cohesion does not hold it; K0 >= " << hi
    << " starts inside (Jaky's 1 - sin(phi) = " << 1 - std::sin(s.phi * math::pi / 180) << ")";
  warnings_.push_back(w.str());
}

template <int D>
void System<D>::set_initial_stress(const HostParticles& hp) {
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
      if (it == water_top.end())
        water_top[key] = top;
      else
        it->second = std::max(it->second, top);
    }
  const double rho_w = case_.coupling.active ? case_.fluids[case_.coupling.water].density : 0.0;
  auto sigma = Kokkos::create_mirror_view(P_.sigma);
  Kokkos::deep_copy(sigma, Real(0));
  for (auto& col : columns) {
    auto& ids = col.second;
    std::sort(ids.begin(), ids.end(),
              [&](int a, int b) { return hp.x[a][D - 1] > hp.x[b][D - 1]; });
    const auto top = water_top.find(col.first);
    double above = 0;  // weight per unit area of the rows above
    for (int i : ids) {
      const SoilSpec& s = case_.soils[hp.material[i]];
      const bool submerged =
          top != water_top.end() && hp.x[i][D - 1] < top->second && s.saturable();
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
void System<D>::seed_grains(double* rmin_out, double* rmax_out) {
  const Case& c = case_;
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
      if (D == 3)
        for (int a = 0; a < 3; ++a) w(i, a) = Real(s.w[a]);
      else
        w(i, 0) = Real(s.w[2]);
      const double rho = c.dem.materials[s.mat].density;
      // spheres in 3D; disks of unit thickness (1 m) in 2D
      const double mass =
          D == 3 ? rho * 4.0 / 3.0 * M_PI * s.r * s.r * s.r : rho * M_PI * s.r * s.r;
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
  *rmin_out = rmin;
  *rmax_out = rmax;
}

#define GEOSPH_INITIAL_STATE(D)                                                         \
  template void System<D>::fill_particles(const HostParticles&);                        \
  template void System<D>::warn_geostatic_yield(const SoilSpec&, const DruckerPrager&); \
  template void System<D>::set_initial_stress(const HostParticles&);                    \
  template void System<D>::seed_grains(double*, double*);
GEOSPH_INITIAL_STATE(2)
GEOSPH_INITIAL_STATE(3)

}  // namespace geosph
