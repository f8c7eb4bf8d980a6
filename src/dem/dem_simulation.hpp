// A grain (DEM) simulation in D dimensions: the grains on device, their neighbour table, the
// contact-law tables and walls, and the velocity-Verlet stepper. Host orchestration only; the
// contact physics lives in kernels/dem/. Same run loop, snapshots, probes and restart as the
// SPH Simulation (sim/run.cpp drives either).
#pragma once
#include <string>
#include <vector>

#include "case/case.hpp"
#include "dem/box_walls.hpp"
#include "dem/dem_kernels.hpp"
#include "dem/dem_params.hpp"
#include "dem/grains.hpp"
#include "io/snapshot.hpp"
#include "neighbour/cell_grid.hpp"

namespace geosph {

template <int D>
class DemSimulation {
 public:
  explicit DemSimulation(const Case& c);  // throws InputError

  void initialise();                        // neighbour table and forces at t = 0
  void restore(const SnapshotData& s);      // bit-identical continuation
  SnapshotData capture(int index) const;
  double next_dt() const { return dt_; }
  void advance(double dt);                  // throws RunError naming the grain
  std::vector<double> probe_values();

  double time() const { return time_; }
  long step() const { return step_; }
  int particles() const { return G_.n; }
  long table_builds() const { return builds_; }
  double time_step() const { return dt_; }
  double critical_time() const { return t_crit_; }
  double skin() const { return skin_; }
  const Case& config() const { return case_; }

  Grains<D>& grains() { return G_; }
  const DemParams& params() const { return prm_; }
  // Rebuilds the neighbour table now (the stepper does when a grain moved half the skin).
  void rebuild_table();

 private:
  void fail_on_bad_grain();
  [[noreturn]] void fail_on_unpaired(int grain) const;  // RunError naming it
  void use_laws(bool preparation);  // uploads the preparation or the final contact-law table
  double box_length(int axis) const;
  std::vector<double> wall_loads() const;  // elastic normal force on each wall (last control)
  double box_probe(const ProbeSpec& pr);
  SnapshotField contact_network() const;  // the snapshot's force-chain table

  Case case_;
  Grains<D> G_;
  DemParams prm_;
  CellGrid<D> grid_;
  GrainTableScratch old_;
  std::vector<ContactLaw> laws_final_, laws_prep_, wall_laws_final_, wall_laws_prep_;
  bool preparing_ = false;
  bool moving_walls_ = false;
  double dt_ = 0, t_crit_ = 0, skin_ = 0;
  double time_ = 0;
  long step_ = 0;
  long builds_ = 0;
};

}  // namespace geosph
