// One simulation in D dimensions: the particle set on device, the cell grid, the material
// tables, and the time stepper. Host orchestration only; the physics lives in kernels/.
#pragma once
#include <string>
#include <vector>

#include "boundary/wall_motion.hpp"
#include "case/case.hpp"
#include "coupling/coupling_params.hpp"
#include "core/materials.hpp"
#include "core/particles.hpp"
#include "diagnostics/step_scan.hpp"
#include "geometry/fill.hpp"
#include "io/snapshot.hpp"
#include "neighbour/cell_grid.hpp"
#include "neighbour/reorder.hpp"
#include "soil/soil_rates.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/sph_params.hpp"

namespace geosph {

// A soil or fluid particle removed because it left the domain (Simulation::take_escaped).
struct EscapedParticle {
  double time = 0;
  Kind kind = Kind::Fluid;
  double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  double rho = 0;
};

template <int D>
class Simulation {
 public:
  // Builds particles from the case geometry and derives every constant. Throws InputError.
  explicit Simulation(const Case& c);

  // Fresh start: neighbour lists, wall state and the forces at t = 0.
  void initialise();
  // Restart: takes the state of a snapshot (forces included), so stepping on is bit-identical.
  void restore(const SnapshotData& s);
  SnapshotData capture(int index) const;

  // Time step from the CFL and force conditions on the current state (multi-rate: the water's).
  double next_dt() const;
  // Soil sub-steps an outer step of dt takes (1 unless [coupling] multi_rate), and the last step's.
  int soil_substeps(double dt) const;
  int last_substeps() const { return last_substeps_; }
  // One kick-drift-kick step. Throws RunError naming the particle if the state goes bad.
  void advance(double dt);

  // Probe values, in the case's probe order.
  std::vector<double> probe_values();

  double time() const { return time_; }
  long step() const { return step_; }
  int particles() const { return P_.n; }
  int walls() const { return P_.n_wall; }
  int soil() const { return P_.n_soil; }
  int fluid() const { return P_.n - P_.n_wall - P_.n_soil; }
  // Soil and fluid particles removed so far because they left the domain ([domain] escaped).
  int escaped_soil() const { return escaped_soil_; }
  int escaped_fluid() const { return escaped_fluid_; }
  // The removals since the last call, for the caller to report.
  std::vector<EscapedParticle> take_escaped();
  double smoothing_length() const { return prm_.kernel.h; }
  double sound_speed() const { return c_max_; }  // largest of the fluids' c0 and the soils' P-wave speed
  const StepScan& scan() const { return scan_; }
  long neighbour_row_builds() const { return row_builds_; }
  const Case& config() const { return case_; }
  // Speed of sound each fluid ended up with (given, or 10 x the expected maximum speed).
  const std::vector<double>& fluid_sound_speeds() const { return c0_; }
  const std::vector<std::string>& warnings() const { return warnings_; }  // set-up warnings, for the user

  // Direct access for tests and benchmarks.
  // One force evaluation at the current state and time; update = false uses grid() as it is
  // (a test's own cell list) instead of updating the neighbour rows first.
  void evaluate_forces_for_test(bool update = true) {
    hold_neighbours_ = !update;
    evaluate_forces(time_);
    hold_neighbours_ = false;
  }
  Particles<D>& particle_views() { return P_; }
  CellGrid<D>& grid() { return grid_; }
  // What the Verlet rows leave out: no-slip walls' rows hold no walls (the Adami pass reads none).
  RowFloor row_floor() const { return RowFloor{P_.n_wall, P_.mat, lean_walls_}; }
  const SphParams<D>& sph_params() const { return prm_; }
  const FluidTable& fluid_table() const { return fluids_; }
  const WallTable& wall_table() const { return walls_; }
  const SoilTable& soil_table() const { return soils_; }
  // Soil-water coupling: whether it runs, its grid (support 2 h_n) and constants.
  bool coupled() const { return case_.coupling.active; }
  CellGrid<D>& coupling_grid() { return grid_c_; }
  // walls and soil only, at the porosity support (porosity) or the SPH support (interaction)
  CellGrid<D>& solid_grid(bool porosity_support) { return porosity_support ? grid_cs_ : grid_s_; }
  const CouplingParams<D>& coupling_params() const { return cp_; }
  // P-wave speed sqrt((K + 4G/3) / rho) of each soil.
  const std::vector<double>& soil_wave_speeds() const { return c_soil_; }

 private:
  // Neighbour build, wall extrapolation and force evaluation on the current positions, with
  // gravity (and damping) of time t.
  void evaluate_forces(double t);
  void evaluate_soil_forces(double t);  // multi-rate sub-step: soil passes only, coupling held
  void set_time(double t);              // time-dependent parameters (gravity ramp, damping)
  double stable_dt(double c, double visc) const;
  void build_coupling_grids();  // CFL, force and viscous limits for wave speed c
  // grid_'s Verlet rows, rebuilt when stale or when a particle has moved half the skin since the
  // last build (the cell list every call when the skin is 0)
  void update_neighbours();
  bool rows_outrun() const;  // a particle may have moved half the skin since the rows' build
  void check_state();  // scan soil and fluid; throw RunError on the first bad particle
  bool remove_escaped();  // remove the soil and fluid outside the domain; false if there were none
  void set_initial_stress(const HostParticles& hp);  // geostatic sigma of the soil (host, once)
  void warn_geostatic_yield(const SoilSpec& s, const DruckerPrager& cone);  // adds to warnings_
  double probe_displacement(const ProbeSpec& pr, int* count) const;  // mean soil displacement in the probe's box
  void fill_pores();  // fresh start: water in the soil takes rho~ = n rho_w(p) and m = rho~ dp^D

  Case case_;
  std::vector<std::string> warnings_;
  Particles<D> P_;
  CellGrid<D> grid_;     // every particle, SPH support; Verlet rows unless [sph] neighbour_skin = 0
  double skin_ = 0;      // Verlet skin (m)
  bool rows_stale_ = true;  // particles reordered or removed since the rows were built
  FluidScratch fluid_scratch_;          // the water gather's records (sph/fluid_rates.hpp)
  SoilScratch soil_scratch_;            // the soil gather's (soil/soil_rates.hpp)
  ReorderScratch<D> reorder_scratch_;  // kept between reorders: they allocate nothing after the first
  bool hold_neighbours_ = false;  // evaluate_forces_for_test(false)
  long row_builds_ = 0;
  CellGrid<D> grid_c_;  // coupling passes (support 2 h_n); empty when not coupled
  CellGrid<D> grid_s_;   // walls and soil only (SPH support): the water's interaction, multi-rate sub-steps
  CellGrid<D> grid_cs_;  // walls and soil only (porosity support): the water's porosity
  CouplingParams<D> cp_;
  FluidTable fluids_;
  WallTable walls_;
  IntView lean_walls_;   // per wall material: 1 where its rows leave walls out (no-slip)
  SoilTable soils_;
  MotionTable motions_;  // prescribed wall motions (boundary/wall_motion.hpp)
  SphParams<D> prm_;
  VectorView<D> probe_points_, stress_points_;
  IntView stress_components_;
  ScalarView probe_out_, stress_out_;
  std::vector<double> probe_across_;  // per probe: the soil's width across a thickness front (1 in 2D)
  std::vector<double> c0_, c_soil_;
  double visc_max_ = 0;  // largest alpha c over the materials (viscous time step)
  double c_max_ = 0;
  double c_fluid_ = 0, c_soil_max_ = 0;     // fastest wave of the water (pore water included), of the soil
  double visc_fluid_ = 0, visc_soil_ = 0;   // largest alpha c of each phase
  bool multi_rate_ = false;
  int last_substeps_ = 1;
  int moving_made_ = 0;  // soil and fluid particles the case made (the escaped fraction's base)
  int escaped_soil_ = 0, escaped_fluid_ = 0;
  std::vector<EscapedParticle> escaped_log_;
  double time_ = 0;
  long step_ = 0;
  StepScan scan_;
};

}  // namespace geosph
