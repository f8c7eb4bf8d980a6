// Set-up: the grains' contact-law tables (final and preparation), their plane walls and the
// servo box, gravity and the periodic box, the time step from the Rayleigh time, the skin.
#include <algorithm>

#include "dem/contact_table.hpp"
#include "sim/system.hpp"

namespace geosph {

template <int D>
void System<D>::build_grain_tables(double rmin, double rmax) {
  const Case& c = case_;
  const int nw = int(c.dem.walls.size());
  // contact laws
  const int nm = int(c.dem.materials.size());
  gp_.materials = nm;
  gp_.n_walls = nw;
  gp_.laws = Kokkos::View<ContactLaw*>("geosph::dem::laws", nm * nm);
  gp_.wall_laws = Kokkos::View<ContactLaw*>("geosph::dem::wall_laws", std::max(1, nw * nm));
  gp_.walls = Kokkos::View<WallPlane*>("geosph::dem::walls", std::max(1, nw));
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
    auto wh = Kokkos::create_mirror_view(gp_.walls);
    for (int k = 0; k < nw; ++k) {
      const GrainWallSpec& ws = c.dem.walls[k];
      for (int a = 0; a < D; ++a) {
        wh(k).p[a] = Real(ws.point[a]);
        wh(k).n[a] = Real(ws.normal[a]);
        wh(k).u[a] = Real(ws.velocity[a]);
        grain_moving_walls_ = grain_moving_walls_ || ws.velocity[a] != 0;
      }
      for (int p = 0; p < nm; ++p) {
        wall_laws_final_[k * nm + p] = make_contact_law(c, p, ws.material, false);
        wall_laws_prep_[k * nm + p] = make_contact_law(c, p, ws.material, true);
      }
    }
    Kokkos::deep_copy(gp_.walls, wh);
    use_grain_laws(c.dem.preparation_end > 0);
  }
  gp_.wall_load = Kokkos::View<double*>("geosph::dem::wall_load", std::max(1, 3 * nw));
  gp_.box = Kokkos::View<BoxControl*>("geosph::dem::box", 1);
  if (c.dem.box.active) {
    const GrainBoxSpec& b = c.dem.box;
    BoxControl bc;
    for (int k = 0; k < nw; ++k)
      if (c.dem.walls[k].box_axis >= 0)
        bc.wall[c.dem.walls[k].box_axis][c.dem.walls[k].box_side] = k;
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
    auto bh = Kokkos::create_mirror_view(gp_.box);
    bh(0) = bc;
    Kokkos::deep_copy(gp_.box, bh);
    gp_.has_box = 1;
    grain_moving_walls_ = true;
  }
  for (int a = 0; a < D; ++a) {
    gp_.gravity[a] = Real(c.gravity[a]);
    gp_.lo[a] = Real(c.domain_min[a]);
    gp_.length[a] = Real(c.domain_max[a] - c.domain_min[a]);
    gp_.periodic[a] = c.periodic[a] ? 1 : 0;
  }
  gp_.local_damping = Real(c.dem.local_damping);
  // time step and skin
  grain_t_crit_ = geosph::critical_time(c, rmin);
  grain_dt_ = c.dem.dt > 0 ? c.dem.dt : c.dem.dt_factor * grain_t_crit_;
  grain_skin_ = c.dem.skin > 0 ? c.dem.skin : 0.2 * rmax;
}

template <int D>
void System<D>::use_grain_laws(bool preparation) {
  grain_preparing_ = preparation;
  const std::vector<ContactLaw>& a = preparation ? laws_prep_ : laws_final_;
  const std::vector<ContactLaw>& b = preparation ? wall_laws_prep_ : wall_laws_final_;
  auto lh = Kokkos::create_mirror_view(gp_.laws);
  for (std::size_t k = 0; k < a.size(); ++k) lh(k) = a[k];
  Kokkos::deep_copy(gp_.laws, lh);
  auto wl = Kokkos::create_mirror_view(gp_.wall_laws);
  for (std::size_t k = 0; k < b.size(); ++k) wl(k) = b[k];
  Kokkos::deep_copy(gp_.wall_laws, wl);
}

template void System<2>::build_grain_tables(double, double);
template void System<3>::build_grain_tables(double, double);
template void System<2>::use_grain_laws(bool);
template void System<3>::use_grain_laws(bool);

}  // namespace geosph
