// `geosph sweep`: one case run at several values of one key (a convergence study across particle
// spacings, typically), collected into one table, sweep.csv, and a plot of it, sweep.png.
#pragma once
#include <string>
#include <vector>

namespace geosph {

struct SweepOptions {
  std::string case_file;
  std::vector<std::string> sets;    // --set overrides shared by every run
  std::string key;                  // the swept key, e.g. "dp"
  std::vector<std::string> values;  // its values, e.g. {"width/20", "width/40"}
  std::string out_dir;              // run_<i>/ per value, sweep.csv, sweep.png
  bool quiet = false;
};

// Parses "KEY=v1,v2,v3" into key and values; throws InputError naming what is wrong.
void parse_set_list(const std::string& spec, SweepOptions& opt);

struct SweepResult {
  int status = 0;        // 0 all runs finished; else the interrupted run's status
  int runs = 0;          // rows in sweep.csv
  bool plotted = false;  // sweep.png written
  std::string note;      // why there is no plot, if there is none
};

// Runs every value in turn (each in out_dir/run_<i>), rewriting sweep.csv (atomically) after each
// run so an interrupted sweep keeps the finished rows; then plots with tools/plot_sweep.py.
// Throws InputError / RunError as run_case does, before or after some rows were written.
SweepResult run_sweep(const SweepOptions& opt);

}  // namespace geosph
