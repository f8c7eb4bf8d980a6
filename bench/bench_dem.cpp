// DEM grains (kernels/dem/): the whole step, the contact-force passes and the neighbour-table
// build on cases/dem/dem_settle_3d.toml (the peers' 20,000-sphere settle, 200 steps in, as the
// peers time it after their 200 warm-up steps). Rates: particle-steps/s (a step), contact
// evaluations/s (every table entry of a pair, touching or not, once), grains/s (a table build).
#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <memory>

#include "case/case.hpp"
#include "dem/dem_kernels.hpp"
#include "sim/system.hpp"

namespace geosph::bench {
namespace {

std::unique_ptr<System<3>> settling() {
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/dem/dem_settle_3d.toml", {});
  auto sim = std::make_unique<System<3>>(c);
  sim->initialise();
  for (int k = 0; k < 200; ++k) sim->advance(sim->next_dt());
  return sim;
}

// pairs in the table (each once) and those touching
void count_pairs(System<3>& sim, benchmark::State& state) {
  const GrainTotals t = grain_totals(sim.grains(), sim.grain_params());
  auto nn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.grains().nn);
  double entries = 0;
  for (int i = 0; i < sim.particles(); ++i) entries += nn(i);
  state.counters["table_pairs"] = entries / 2;
  state.counters["contacts"] = t.contacts;
}

void BM_DemSettleStep(benchmark::State& state) {
  auto sim = settling();
  for (auto _ : state) {
    sim->advance(sim->next_dt());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * sim->particles());
  state.counters["grains"] = sim->particles();
}

void BM_DemContactForces(benchmark::State& state) {
  auto sim = settling();
  const double dt = sim->next_dt();
  for (auto _ : state) {
    grain_forces(sim->grains(), sim->grain_params(), dt);
    Kokkos::fence();
  }
  auto nn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim->grains().nn);
  double entries = 0;
  for (int i = 0; i < sim->particles(); ++i) entries += nn(i);
  state.SetItemsProcessed(state.iterations() * (long long)(entries / 2));
  count_pairs(*sim, state);
}

void BM_DemNeighbourBuild(benchmark::State& state) {
  auto sim = settling();
  for (auto _ : state) {
    sim->rebuild_table();
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * sim->particles());
  count_pairs(*sim, state);
}

}  // namespace

BENCHMARK(BM_DemSettleStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DemContactForces)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DemNeighbourBuild)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace geosph::bench
