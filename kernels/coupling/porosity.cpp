#include "coupling/porosity.hpp"

#include "sph/tait_eos.hpp"

namespace geosph {

template <int D>
struct Porosity {
  using Fields = ParticleFields<D, porosity_access.fields()>;
  Fields P;
  CellGrid<D> grid;
  CellGrid<D> water_grid;  // every particle (the water's second scan); grid for the soil
  SoilTable soils;
  FluidTable fluids;
  WallTable walls;
  CouplingParams<D> cp;
  bool wet_only;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Vec<D> x_i = load<D>(P.x, i);
    const bool soil_i = i < P.soil_end();
    if (wet_only && !soil_i) return;
    const Real W0 = cp.porosity_kernel.W(Real(0));
    Real solid = 0, soil_fill = 0, water = 0, walls_in = 0;
    if (soil_i) {  // the carrier itself
      const Real rg = soils(P.mat(i)).grain_density;
      solid = rg > Real(0) ? W0 * P.m(i) / rg : Real(0);
      soil_fill = W0 * P.m(i) / P.rho(i);
    } else {
      water = W0 * P.m(i) / P.rho(i);
    }
    // water with no soil in reach reads n = 1 whatever its walls: it skips the scans
    const bool near_soil =
        soil_i || !beyond_soil(cp, grid.periodic, x_i, cp.porosity_kernel.support());
    if (near_soil)
      grid.template for_each_neighbour<true, true>(
          x_i, i, [&](int j, const Vec<D>&, Real r) GEOSPH_INLINE_LAMBDA {
            const int kind_j = P.kind(j);
            const Real W = cp.porosity_kernel.W(r);
            if (kind_j == int(Kind::Wall)) {
              const WallMaterial wm = walls(P.mat(j));
              if (!wm.sieve)
                walls_in += W * P.m(j) / wm.rho_ref;  // a sieve is pore space for the water
              return;
            }
            if (kind_j == int(Kind::Soil)) {
              const Real rg = soils(P.mat(j)).grain_density;  // 0: a film, no grains
              if (rg > Real(0)) solid += W * P.m(j) / rg;
              soil_fill += W * P.m(j) / P.rho(j);
            } else if (soil_i) {
              water += W * P.m(j) / P.rho(j);
            }
          });
    // the part of the support that is neither wall nor air: soil or water fill it
    const Real open = math::max(Real(1) - walls_in, Real(0.25));
    if (!soil_i && solid > Real(0) && soil_fill < open)  // near a soil surface: is it under water?
      water_grid.template for_each_neighbour<true, true>(
          x_i, i, [&](int j, const Vec<D>&, Real r) GEOSPH_INLINE_LAMBDA {
            if (P.kind(j) == int(Kind::Fluid)) water += cp.porosity_kernel.W(r) * P.m(j) / P.rho(j);
          });
    const Real filled = math::min(open, math::max(soil_fill, water));
    const Real n = math::min(math::max(Real(1) - solid / filled, cp.min_porosity), Real(1));
    if (soil_i) {
      if (!wet_only) P.porosity(i) = n;
      P.wet(i) = math::min(water / filled, Real(1));
    } else {
      P.porosity(i) = n;
      P.p(i) = tait_pressure(fluids(P.mat(i)), P.rho(i) / n);
    }
  }
};

template <int D>
void compute_porosity(const Particles<D>& P, const CellGrid<D>& grid, const CellGrid<D>& solid_grid,
                      const SoilTable& soils, const FluidTable& fluids, const WallTable& walls,
                      const CouplingParams<D>& cp, bool wet_only) {
  // Dynamic schedule: the work per particle varies (water near a soil surface scans twice; the
  // static split left a thread waiting a third of the 3D submerged column's run). Each particle
  // writes only itself, so the results do not depend on it.
  using Dynamic = Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>>;
  const typename Porosity<D>::Fields F(P);
  if (P.soil_end() > P.soil_begin())
    Kokkos::parallel_for("geosph::coupling::porosity_soil", Dynamic(P.soil_begin(), P.soil_end()),
                         Porosity<D>{F, grid, grid, soils, fluids, walls, cp, wet_only});
  if (!wet_only && P.fluid_end() > P.fluid_begin())
    Kokkos::parallel_for("geosph::coupling::porosity_water",
                         Dynamic(P.fluid_begin(), P.fluid_end()),
                         Porosity<D>{F, solid_grid, grid, soils, fluids, walls, cp, wet_only});
}

template <int D>
void fill_pores_with_water(const Particles<D>& P, Real volume) {
  if (P.fluid_end() <= P.fluid_begin()) return;
  auto rho = P.rho, m = P.m, n = P.porosity;
  Kokkos::parallel_for(
      "geosph::coupling::fill_pores", Kokkos::RangePolicy<>(P.fluid_begin(), P.fluid_end()),
      KOKKOS_LAMBDA(int i) {
        if (!(n(i) < Real(1))) return;
        m(i) = n(i) * rho(i) * volume;
        rho(i) *= n(i);
      });
}

template <int D>
void find_soil_box(const Particles<D>& P, CouplingParams<D>& cp) {
  for (int a = 0; a < D; ++a) {
    cp.soil_lo[a] = Kokkos::reduction_identity<Real>::min();  // no soil: an empty box
    cp.soil_hi[a] = Kokkos::reduction_identity<Real>::max();
  }
  if (P.soil_end() <= P.soil_begin()) return;
  auto x = P.x;
  for (int a = 0; a < D; ++a) {  // min and max are exact: any order gives the same box
    Kokkos::MinMaxScalar<Real> box;
    Kokkos::parallel_reduce(
        "geosph::coupling::soil_box", Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
        KOKKOS_LAMBDA(int i, Kokkos::MinMaxScalar<Real>& b) {
          const Real v = x(i, a);
          if (v < b.min_val) b.min_val = v;
          if (v > b.max_val) b.max_val = v;
        },
        Kokkos::MinMax<Real>(box));
    cp.soil_lo[a] = box.min_val;
    cp.soil_hi[a] = box.max_val;
  }
}

template void find_soil_box<2>(const Particles<2>&, CouplingParams<2>&);
template void find_soil_box<3>(const Particles<3>&, CouplingParams<3>&);
template void fill_pores_with_water<2>(const Particles<2>&, Real);
template void fill_pores_with_water<3>(const Particles<3>&, Real);
template void compute_porosity<2>(const Particles<2>&, const CellGrid<2>&, const CellGrid<2>&,
                                  const SoilTable&, const FluidTable&, const WallTable&,
                                  const CouplingParams<2>&, bool);
template void compute_porosity<3>(const Particles<3>&, const CellGrid<3>&, const CellGrid<3>&,
                                  const SoilTable&, const FluidTable&, const WallTable&,
                                  const CouplingParams<3>&, bool);

}  // namespace geosph
