// WCSPH kernels: neighbour build, the fused density + momentum gather, Adami walls, whole step.
// Rates: items_per_second = particle-steps/s (or particles/s for one kernel); "interactions/s"
// counts fluid neighbour pairs evaluated.
#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "boundary/adami_wall.hpp"
#include "neighbour/reorder.hpp"
#include "sph/fluid_rates.hpp"

namespace geosph::bench {


template <int D>
void BM_NeighbourBuild(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  for (auto _ : state) {
    build_cell_list(sim->grid(), P.x, P.n);
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * P.n);
  state.counters["particles"] = P.n;
}

// The Verlet rows (support + skin) of every particle: a cell list and one filling scan.
template <int D>
void BM_VerletRows(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  for (auto _ : state) {
    build_verlet_rows(sim->grid(), P.x, P.x, P.n, sim->row_floor());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * P.n);
  state.counters["particles"] = P.n;
  int entries = 0;
  auto count = sim->grid().row_count;
  Kokkos::parallel_reduce(
      "bench::row_entries", Kokkos::RangePolicy<>(0, P.n), KOKKOS_LAMBDA(int i, int& e) { e += count(i); }, entries);
  state.counters["row entries/particle"] = double(entries) / P.n;
  state.counters["row stride"] = sim->grid().row_stride;
}

// The periodic reorder: a cell list, the (kind, cell) sort and every field permuted (scratch kept
// between calls, as a run keeps it).
template <int D>
void BM_Reorder(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  ReorderScratch<D> scratch;
  for (auto _ : state) {
    build_cell_list(sim->grid(), P.x, P.n);
    reorder_by_cell(P, sim->grid(), scratch);
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * P.n);
  state.counters["particles"] = P.n;
}

// The water gather (in 2D on AVX-512 hosts the SIMD lanes across particles, sph/fluid_lanes.hpp);
// BM_FluidRatesScalar: the scalar gather it replaces there.
template <int D, bool Lanes = true>
void BM_FluidRates(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  const double pairs = fluid_interactions(*sim);
  FluidScratch scratch;
  scratch.lanes = Lanes;
  for (auto _ : state) {
    compute_fluid_rates(P, sim->grid(), sim->fluid_table(), sim->wall_table(), sim->sph_params(), scratch);
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * (P.n - P.n_wall));
  state.counters["particles"] = P.n;
  state.counters["interactions/s"] =
      benchmark::Counter(pairs * double(state.iterations()), benchmark::Counter::kIsRate);
}

template <int D>
void BM_AdamiWalls(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  for (auto _ : state) {
    extrapolate_wall_state(P, sim->grid(), sim->fluid_table(), sim->wall_table(), sim->soil_table(),
                           sim->sph_params());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * P.n_wall);
  state.counters["wall_particles"] = P.n_wall;
}

template <int D>
void BM_FullStep(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  const double pairs = fluid_interactions(*sim);
  for (auto _ : state) {
    sim->advance(sim->next_dt());
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * sim->particles());
  state.counters["particles"] = sim->particles();
  state.counters["interactions/s"] =
      benchmark::Counter(pairs * double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_NeighbourBuild, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_VerletRows, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_Reorder, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_FluidRates, 2) GEOSPH_SIZES_2D;
template <int D>
void BM_FluidRatesScalar(benchmark::State& state) { BM_FluidRates<D, false>(state); }
BENCHMARK_TEMPLATE(BM_FluidRatesScalar, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_AdamiWalls, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_FullStep, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_NeighbourBuild, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_VerletRows, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_FluidRates, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_AdamiWalls, 3) GEOSPH_SIZES_3D;
BENCHMARK_TEMPLATE(BM_FullStep, 3) GEOSPH_SIZES_3D;


}  // namespace geosph::bench

#include "diagnostics/step_scan.hpp"
#include "integrate/predictor_corrector.hpp"
namespace geosph::bench {
template <int D>
void BM_PredictCorrect(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  for (auto _ : state) {
    predict(P, sim->grid(), sim->fluid_table(), sim->soil_table(), Real(1e-9));
    correct(P, sim->grid(), sim->fluid_table(), sim->soil_table(), Real(1e-9));
    Kokkos::fence();
  }
  state.SetItemsProcessed(state.iterations() * P.n);
}
template <int D>
void BM_StepScan(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  auto& P = sim->particle_views();
  for (auto _ : state) {
    auto s = scan_particles(P, sim->grid(), false);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations() * P.n);
}
BENCHMARK_TEMPLATE(BM_PredictCorrect, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_StepScan, 2) GEOSPH_SIZES_2D;
}  // namespace geosph::bench

namespace geosph::bench {
// The neighbour loop alone (distance checks, no physics): how much of the force loop is search.
template <int D>
void BM_NeighbourLoopOnly(benchmark::State& state) {
  auto sim = dam_break<D>(int(state.range(0)));
  double pairs = 0;
  for (auto _ : state) pairs = fluid_interactions(*sim);
  state.SetItemsProcessed(state.iterations() * (sim->particles() - sim->walls()));
  state.counters["interactions/s"] =
      benchmark::Counter(pairs * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_NeighbourLoopOnly, 2) GEOSPH_SIZES_2D;
BENCHMARK_TEMPLATE(BM_NeighbourLoopOnly, 3) GEOSPH_SIZES_3D;
}  // namespace geosph::bench
