// Shared set-up for the benchmarks: a dam-break lattice from the case files in cases/, at a
// spacing chosen to give about the requested particle count, 200 steps into the collapse.
#pragma once
#include <cmath>
#include <memory>
#include <string>

#include "case/case.hpp"
#include "sim/simulation.hpp"

namespace geosph::bench {

// dp = a / N gives about 2 N^2 fluid particles (+ walls) in 2D, N^3 (+ as many walls) in 3D.
template <int D>
std::unique_ptr<Simulation<D>> dam_break(int target_particles) {
  const std::string file = std::string(GEOSPH_SOURCE_DIR) +
                           (D == 2 ? "/cases/dam_break_2d.toml" : "/cases/dam_break_3d.toml");
  const double n = D == 2 ? std::sqrt(target_particles / 2.25) : std::cbrt(target_particles / 1.6);
  const Case c = load_case(file, {"dp=a/" + std::to_string(int(std::round(n)))});
  auto sim = std::make_unique<Simulation<D>>(c);
  sim->initialise();
  // Let the column start to collapse: a moving, slightly disordered state measures the branchy
  // neighbour loop honestly (a perfect lattice flatters branch prediction).
  for (int k = 0; k < 200; ++k) sim->advance(sim->next_dt());
  return sim;
}

// Neighbour pairs (ordered, i != j, inside the support) of fluid particles: the interactions
// that one force evaluation computes.
template <int D>
double fluid_interactions(Simulation<D>& sim);

}  // namespace geosph::bench
