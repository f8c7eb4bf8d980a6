// Shared set-up for the benchmarks: a dam-break lattice from the case files in cases/, at a
// spacing chosen to give about the requested particle count, 200 steps into the collapse.
#pragma once
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "sim/system.hpp"

// The particle counts every benchmark is registered at (Google Benchmark's registration chain):
// 2D at 10k / 40k / 160k particles, 3D at 40k, wall-clock milliseconds.
#define GEOSPH_SIZES_2D ->Arg(10000)->Arg(40000)->Arg(160000)->Unit(benchmark::kMillisecond)->UseRealTime()
#define GEOSPH_SIZES_3D ->Arg(40000)->Unit(benchmark::kMillisecond)->UseRealTime()

namespace geosph::bench {

// A case from cases/ at dp = LENGTH / n, 200 steps in: a moving, slightly disordered state
// measures the branchy neighbour loop honestly (a perfect lattice flatters branch prediction).
// GEOSPH_BENCH_SET="KEY=VALUE" adds one case setting for A/B runs (e.g. sph.neighbour_skin=0).
template <int D>
std::unique_ptr<System<D>> started(const std::string& case_name, const std::string& length, double n) {
  std::vector<std::string> sets = {"dp=" + length + "/" + std::to_string(int(std::round(n)))};
  if (const char* extra = std::getenv("GEOSPH_BENCH_SET")) sets.push_back(extra);
  const Case c = load_case(std::string(GEOSPH_SOURCE_DIR) + "/cases/" + case_name, sets);
  auto sim = std::make_unique<System<D>>(c);
  sim->initialise();
  for (int k = 0; k < 200; ++k) sim->advance(sim->next_dt());
  return sim;
}

// dp = a / N gives about 2 N^2 fluid particles (+ walls) in 2D, N^3 (+ as many walls) in 3D.
template <int D>
std::unique_ptr<System<D>> dam_break(int target_particles) {
  return started<D>(D == 2 ? "dam_break_2d.toml" : "dam_break_3d.toml", "a",
                    D == 2 ? std::sqrt(target_particles / 2.25) : std::cbrt(target_particles / 1.6));
}

// Neighbour pairs (ordered, i != j, inside the support) of the particles [begin, end), not
// counting neighbours of kind `skip` (-1: count all): the interactions one gather computes.
template <int D>
double neighbour_pairs(System<D>& sim, int begin, int end, int skip = -1) {
  const Particles<D> P = sim.particle_views();
  const CellGrid<D> g = sim.grid();
  long long total = 0;
  Kokkos::parallel_reduce(
      "geosph::bench::count_pairs", Kokkos::RangePolicy<>(begin, end),
      KOKKOS_LAMBDA(int i, long long& s) {
        g.for_each_neighbour(load<D>(P.x, i), i, [&](int j, const Vec<D>&, Real) {
          if (P.kind(j) != skip) ++s;
        });
      },
      total);
  return double(total);
}

// The fluid gather's interactions (fluid particles with every neighbour).
template <int D>
double fluid_interactions(System<D>& sim) {
  const Particles<D> P = sim.particle_views();
  return neighbour_pairs(sim, P.fluid_begin(), P.fluid_end());
}

}  // namespace geosph::bench
