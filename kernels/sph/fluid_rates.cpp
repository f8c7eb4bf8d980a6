#include "sph/fluid_rates.hpp"

#include <type_traits>

#include "sph/fluid_gather.hpp"
#include "sph/fluid_lanes.hpp"

namespace geosph {

// Whether the water gather runs as SIMD lanes across particles (sph/fluid_lanes.hpp): host
// AVX-512 in double, one fluid without sieve walls, and a Verlet row for every particle.
template <int D>
bool fluid_lanes(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids,
                 const SphParams<D>& prm, const FluidScratch& scratch) {
  return GEOSPH_FLUID_LANES && scratch.lanes && fluids.extent(0) == 1 && !prm.sieve_walls &&
         !prm.corrected_continuity && grid.rows >= P.n;
}

#if GEOSPH_FLUID_LANES
template <int D>
void launch_fluid_lanes(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids,
                        const WallTable& walls, const SphParams<D>& prm, FluidScratch& scratch) {
  constexpr int W = fluid_record_width<D>;
  scratch.reserve(std::size_t(P.n), std::size_t(P.capacity()), W, "geosph::fluid_records");
  fill_fluid_records(P, scratch.records);
  const ParticleFields<D, fluid_rates_access.fields()> F(P);
  with_kernel_type(prm.kernel.type, [&](auto kernel) {
    constexpr KernelType K = decltype(kernel)::value;
    constexpr int L = FluidLanes<D, false, K>::L;
    const Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>> blocks(
        0, (P.fluid_end() - P.fluid_begin() + L - 1) / L);
    if (P.coupling_fields)
      Kokkos::parallel_for("geosph::sph::fluid_rates_porous_lanes", blocks,
                           FluidLanes<D, true, K>{{F, grid, fluids, walls, prm}, scratch.records});
    else
      Kokkos::parallel_for("geosph::sph::fluid_rates_lanes", blocks,
                           FluidLanes<D, false, K>{{F, grid, fluids, walls, prm}, scratch.records});
  });
}
#endif

template <int D>
void compute_fluid_rates(const Particles<D>& P, const CellGrid<D>& grid, const FluidTable& fluids,
                         const WallTable& walls, const SphParams<D>& prm, FluidScratch& scratch) {
  if (P.fluid_end() <= P.fluid_begin()) return;
#if GEOSPH_FLUID_LANES
  if (fluid_lanes(P, grid, fluids, prm, scratch)) {
    launch_fluid_lanes(P, grid, fluids, walls, prm, scratch);
    return;
  }
#endif
  // Dynamic schedule: work per particle varies (free surface, walls); results do not depend on it
  // because each particle writes only itself.
  const Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>> range(P.fluid_begin(),
                                                                     P.fluid_end());
  const ParticleFields<D, fluid_rates_access.fields()> F(P);
  with_kernel_type(prm.kernel.type, [&](auto kernel) {
    constexpr KernelType K = decltype(kernel)::value;
    if constexpr (D == 2) {
      if (P.coupling_fields && prm.corrected_continuity) {
        Kokkos::parallel_for("geosph::sph::fluid_rates_porous_corrected", range,
                             FluidRates<D, true, false, K, true>{F, grid, fluids, walls, prm});
        return;
      }
    }
    if (P.coupling_fields)
      Kokkos::parallel_for("geosph::sph::fluid_rates_porous", range,
                           FluidRates<D, true, false, K>{F, grid, fluids, walls, prm});
    else if (fluids.extent(0) == 1 && !prm.sieve_walls)
      Kokkos::parallel_for("geosph::sph::fluid_rates_one_fluid", range,
                           FluidRates<D, false, true, K>{F, grid, fluids, walls, prm});
    else
      Kokkos::parallel_for("geosph::sph::fluid_rates", range,
                           FluidRates<D, false, false, K>{F, grid, fluids, walls, prm});
  });
}

template void compute_fluid_rates<2>(const Particles<2>&, const CellGrid<2>&, const FluidTable&,
                                     const WallTable&, const SphParams<2>&, FluidScratch&);
template void compute_fluid_rates<3>(const Particles<3>&, const CellGrid<3>&, const FluidTable&,
                                     const WallTable&, const SphParams<3>&, FluidScratch&);

}  // namespace geosph
