// Shared set-up for the benchmarks: a dam-break lattice from the case files in cases/, at a
// spacing chosen to give about the requested particle count, with its forces evaluated once.
#pragma once
#include <cmath>
#include <memory>
#include <string>

#include "case/case.hpp"
#include "sim/simulation.hpp"

namespace geosph::bench {

// dp = a / N gives about 2 N^2 fluid particles (+ walls) in 2D, N^3 / 2 in 3D's slab.
template <int D>
std::unique_ptr<Simulation<D>> dam_break(int target_particles) {
  const std::string file = std::string(GEOSPH_SOURCE_DIR) +
                           (D == 2 ? "/cases/dam_break_2d.toml" : "/cases/dam_break_3d.toml");
  const double n = D == 2 ? std::sqrt(target_particles / 2.25) : std::cbrt(target_particles / 0.3);
  const Case c = load_case(file, {"dp=a/" + std::to_string(int(std::round(n)))});
  auto sim = std::make_unique<Simulation<D>>(c);
  sim->initialise();
  return sim;
}

// Neighbour pairs (ordered, i != j, inside the support) of fluid particles: the interactions
// that one force evaluation computes.
template <int D>
double fluid_interactions(Simulation<D>& sim);

}  // namespace geosph::bench
