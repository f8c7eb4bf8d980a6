// Running a case end to end: output folder, snapshots on a schedule, probes, progress line,
// restart, Ctrl-C, summary. Used by the CLI and by the regression tests.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "sim/soil_report.hpp"

namespace geosph {

struct RunOptions {
  std::string out_dir;  // output folder (created)
  std::string restart;  // snapshot to continue from, or empty
  bool quiet = false;   // no progress output (tests)
};

struct RunResult {
  int status = 0;   // 0 finished, 130/143 interrupted by a signal
  long steps = 0;   // steps taken in this run
  double time = 0;  // simulated time reached
  int particles = 0;
  int walls = 0, soil = 0, fluid = 0;  // particles by kind
  double wall_seconds = 0;             // step loop only
  double particle_steps_per_second = 0;
  double failure_angle_deg =
      -1;  // soil cases: the failure-surface angle at the end, -1 if none found
  // ... and in the first snapshot of this run that shows one (the first failure: the active wedge
  // before the retrogressive failures that follow), with that snapshot's time; -1 if none
  double first_failure_angle_deg = -1, first_failure_time = -1;
  // soil cases: the deposit front at the end at 1 / 5 / 10 % of the initial height thick
  // (sim/soil_report.hpp), -1 where the deposit is nowhere that thick
  double deposit_front[SoilReport::fronts] = {-1, -1, -1};
  std::vector<std::string> probe_names;
  std::vector<std::vector<double>> probes;  // rows: time, then one value per probe
  // probes with `extremes = true`: the largest and smallest value over the run's rows, and when
  struct Extreme {
    int probe = 0;  // index into probe_names
    double max = 0, t_max = 0, min = 0, t_min = 0;
  };
  std::vector<Extreme> extremes;
  std::string last_snapshot;
};

// Throws InputError (bad case, bad restart file) or RunError (the run failed: non-finite state,
// particle lost; the message names the step, the particle and the last good snapshot).
RunResult run_case(const Case& c, const RunOptions& opt);

// `geosph check`: particle counts, the first time step and an estimated cost, without running.
std::string check_case(const Case& c);

// Kokkos backend, thread count and precision, for --version and summaries.
std::string backend_name();
int backend_threads();

// Installs SIGINT/SIGTERM handlers that ask the run loop to stop at the end of its step.
void install_stop_handlers();

}  // namespace geosph
