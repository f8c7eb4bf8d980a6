// Soil-water coupling (kernels/coupling/): the porosity pass, the interaction passes (carriers,
// then the water's opposite), the whole coupled step, on cases/submerged_column_2d.toml and its 3D
// slab (every soil particle under water, every pass doing its full work) 200 steps into its
// gravity ramp; and the landslide-wave case 1 step at its two spacings, multi-rate and single-rate.
// Rates: items_per_second = particles/s (a pass over every particle of its kind) or
// particle-steps/s (a step: outer steps x all particles; multi-rate's soil sub-steps included).
#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "bench_common.hpp"
#include "coupling/interaction.hpp"
#include "coupling/porosity.hpp"

namespace geosph::bench {

// dp = soil_height / n gives about 1.125 n^2 soil + water particles (+ walls) in 2D; in 3D (the
// slab periodic over 0.16 m, which must hold 11.25 dp: n >= 29) about 18 n^2 particles in all.
template <int D>
std::unique_ptr<System<D>> submerged_column(int target_particles) {
  if (D == 3)
    return started<D>("submerged_column_3d.toml", "soil_height", std::max(29.0, std::sqrt(target_particles / 18.0)));
  return started<D>("submerged_column_2d.toml", "soil_height", std::sqrt(target_particles / 1.125));
}

template <int D>
void BM_Porosity(benchmark::State& state) {
  auto sim = submerged_column<D>(int(state.range(0)));
  const Particles<D>& P = sim->particle_views();
  for (auto _ : state) {
    compute_porosity(P, sim->coupling_grid(), sim->solid_grid(true), sim->soil_table(), sim->fluid_table(),
                     sim->wall_table(), sim->coupling_params());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.n - P.n_wall));
  state.counters["particles"] = P.n - P.n_wall;
}

template <int D>
void BM_Interaction(benchmark::State& state) {
  auto sim = submerged_column<D>(int(state.range(0)));
  const Particles<D>& P = sim->particle_views();
  for (auto _ : state) {
    compute_interaction(P, sim->grid(), sim->solid_grid(false), sim->soil_table(), sim->wall_table(),
                        sim->coupling_params());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.n - P.n_wall));
  state.counters["particles"] = P.n - P.n_wall;
}

template <int D>
void BM_CoupledFullStep(benchmark::State& state) {
  auto sim = submerged_column<D>(int(state.range(0)));
  for (auto _ : state) {
    sim->advance(sim->next_dt());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * sim->particles());
  state.counters["particles"] = sim->particles();
}

// Landslide case 1 at dp = range(0) micrometres; range(1) = 1: multi-rate. Rate per outer step;
// "sim s per wall s" compares the two schemes at equal physics.
void BM_LandslideStep(benchmark::State& state) {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/landslide_wave_case1_2d.toml",
                           {"dp=" + std::to_string(state.range(0) * 1e-6),
                            std::string("coupling.multi_rate=") + (state.range(1) ? "true" : "false")});
  System<2> sim(c);
  sim.initialise();
  for (int k = 0; k < 200; ++k) sim.advance(sim.next_dt());
  double simulated = 0;
  long substeps = 0;
  for (auto _ : state) {
    const double dt = sim.next_dt();
    sim.advance(dt);
    Kokkos::fence();
    simulated += dt;
    substeps += sim.last_substeps();
  }
  state.SetItemsProcessed(state.iterations() * sim.particles());
  state.counters["particles"] = sim.particles();
  state.counters["soil substeps"] = double(substeps) / double(state.iterations());
  state.counters["sim s per wall s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_Porosity, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_Interaction, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_CoupledFullStep, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_Porosity, 3)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Interaction, 3)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_CoupledFullStep, 3)->Arg(16000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LandslideStep)->Args({4000, 1})->Args({4000, 0})->Args({2000, 1})->Args({2000, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace geosph::bench
