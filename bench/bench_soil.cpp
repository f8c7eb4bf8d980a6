// Elasto-plastic soil kernels (Bui et al. 2008): the stress rate (Jaumann + Hooke + plastic flow),
// the plastic return, the artificial stress, the soil gather that builds them, and the whole soil
// step. The state: cases/column_collapse_2d.toml (or _3d) at a spacing giving about the named
// soil particle count, 200 steps into the collapse (failing, flowing and static soil together).
// Rates: items_per_second = soil particles/s (one kernel) or particle-steps/s (full step);
// "interactions/s" counts the soil gather's neighbour pairs (soil and wall neighbours).
#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_common.hpp"
#include "soil/drucker_prager.hpp"
#include "soil/jaumann_stress_rate.hpp"
#include "soil/soil_rates.hpp"

namespace geosph::bench {

// width / N gives N^2 / 2 soil particles in 2D (0.2 x 0.1 m block); the 3D slab is 8 dp deep at
// its default spacing and keeps its depth in metres, so N^2 / 2 x depth / dp.
template <int D>
std::unique_ptr<System<D>> column_collapse(int target_soil) {
  return started<D>(D == 2 ? "column_collapse_2d.toml" : "column_collapse_3d.toml", "width",
                    D == 2 ? std::sqrt(2.0 * target_soil) : std::cbrt(2.0 * target_soil / 0.2));
}

// The soil gather's interactions: soil particles with their soil and wall neighbours.
template <int D>
double soil_interactions(System<D>& sim) {
  const Particles<D> P = sim.particle_views();
  return neighbour_pairs(sim, P.soil_begin(), P.soil_end(), int(Kind::Fluid));
}

// The stress-rate law alone, per particle, from the particle's own stress and a velocity
// gradient made from its velocity and position (varied, so branches are not all alike): the
// cost of jaumann_stress_rate + plastic_multiplier without the neighbour loop.
template <int D>
void BM_SoilStressRate(benchmark::State& state) {
  auto sim = column_collapse<D>(int(state.range(0)));
  const Particles<D> P = sim->particle_views();
  const SoilTable soils = sim->soil_table();
  TensorView out("bench::dsigma", P.n);
  for (auto _ : state) {
    Kokkos::parallel_for(
        "geosph::bench::stress_rate", Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
        KOKKOS_LAMBDA(int i) {
          const SoilMaterial s = soils(P.mat(i));
          VelocityGradient L;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              L.L[a][b] = (a < D && b < D) ? P.v(i, a) * P.x(i, b) * Real(10) : Real(0);
          store_tensor(out, i, jaumann_stress_rate(load_tensor(P.sigma, i), L, s.el, s.yield));
        });
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.soil_end() - P.soil_begin()));
  state.counters["soil"] = P.soil_end() - P.soil_begin();
}

// The return to the Drucker-Prager surface of a trial state sigma + dt dsigma (the integrator's
// update with its return), written to scratch so the state is left as it was.
template <int D>
void BM_PlasticReturn(benchmark::State& state) {
  auto sim = column_collapse<D>(int(state.range(0)));
  const Particles<D> P = sim->particle_views();
  const SoilTable soils = sim->soil_table();
  const Real dt = Real(sim->next_dt());
  TensorView out("bench::sigma", P.n);
  for (auto _ : state) {
    Kokkos::parallel_for(
        "geosph::bench::plastic_return", Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
        KOKKOS_LAMBDA(int i) {
          const SymTensor trial = load_tensor(P.sigma, i) + dt * load_tensor(P.dsigma, i);
          store_tensor(out, i, soils(P.mat(i)).yield.return_to_yield(trial));
        });
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.soil_end() - P.soil_begin()));
}

template <int D>
void BM_ArtificialStress(benchmark::State& state) {
  auto sim = column_collapse<D>(int(state.range(0)));
  const Particles<D>& P = sim->particle_views();
  for (auto _ : state) {
    compute_artificial_stress(P, sim->soil_table());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.soil_end() - P.soil_begin()));
}

// The soil gather: continuity, stress divergence, artificial stress and viscosity, wall traction,
// velocity gradient, stress rate — everything per soil particle in one neighbour loop (in 2D on
// AVX-512 hosts the SIMD lanes across particles, soil/soil_lanes.hpp); BM_SoilRatesRows: the
// SIMD rows they replace there.
template <int D, bool Lanes = true>
void BM_SoilRates(benchmark::State& state) {
  auto sim = column_collapse<D>(int(state.range(0)));
  const Particles<D>& P = sim->particle_views();
  const double pairs = soil_interactions(*sim);
  SoilScratch scratch;
  scratch.lanes = Lanes;
  for (auto _ : state) {
    compute_soil_rates(P, sim->grid(), sim->soil_table(), sim->wall_table(), sim->sph_params(), scratch);
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.soil_end() - P.soil_begin()));
  state.counters["soil"] = P.soil_end() - P.soil_begin();
  state.counters["interactions/s"] =
      benchmark::Counter(pairs * double(state.iterations()), benchmark::Counter::kIsRate);
}

template <int D>
void BM_SoilFullStep(benchmark::State& state) {
  auto sim = column_collapse<D>(int(state.range(0)));
  for (auto _ : state) {
    sim->advance(sim->next_dt());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * sim->particles());
  state.counters["particles"] = sim->particles();
  state.counters["soil"] = sim->soil();
}

BENCHMARK_TEMPLATE(BM_SoilStressRate, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_PlasticReturn, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_ArtificialStress, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_SoilRates, 2) GEOSPH_SIZES_2D;
template <int D>
void BM_SoilRatesRows(benchmark::State& state) {
  BM_SoilRates<D, false>(state);
}
BENCHMARK_TEMPLATE(BM_SoilRatesRows, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_SoilFullStep, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_SoilStressRate, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_ArtificialStress, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_SoilRates, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_SoilFullStep, 3) GEOSPH_SIZES_3D;

}  // namespace geosph::bench
