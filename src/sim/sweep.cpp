#include "sim/sweep.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "case/case.hpp"
#include "io/text_files.hpp"
#include "sim/convergence.hpp"
#include "sim/run.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;

namespace geosph {
namespace {

struct Row {
  std::string value;
  double dp = 0;
  RunResult r;
};

// CSV field: values such as expressions may hold commas or quotes.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string sweep_csv(const std::string& key, const std::vector<Row>& rows, const Case& c) {
  std::ostringstream o;
  const bool soil = !rows.empty() && rows.front().r.soil > 0;
  o << field("set_" + key)
    << ",dp,particles,wall,soil,fluid,steps,wall_seconds,particle_steps_per_second";
  if (soil) {
    o << ",failure_angle_deg";
    for (const char* name : SoilReport::deposit_names) o << "," << name;
  }
  if (!rows.empty()) {
    const RunResult& r0 = rows.front().r;
    for (const auto& n : r0.probe_names) o << "," << field(n);
    for (const auto& e : r0.extremes)
      for (const char* part : {"_max", "_t_max", "_min", "_t_min"})
        o << "," << field(r0.probe_names[e.probe] + part);
    for (const auto& pr : c.probes)
      if (pr.has_reference) o << "," << field(pr.name + "_error");
  }
  o << "\n" << std::setprecision(10);
  for (const auto& row : rows) {
    const RunResult& r = row.r;
    o << field(row.value) << "," << row.dp << "," << r.particles << "," << r.walls << "," << r.soil
      << "," << r.fluid << "," << r.steps << "," << r.wall_seconds << ","
      << r.particle_steps_per_second;
    if (soil) {
      o << "," << r.failure_angle_deg;
      for (double front : r.deposit_front) o << "," << front;
    }
    // each probe's value at the end of the run (the last probes.csv row)
    const std::vector<double>* last = r.probes.empty() ? nullptr : &r.probes.back();
    for (std::size_t k = 0; k < r.probe_names.size(); ++k) {
      o << ",";
      if (last && k + 1 < last->size()) o << (*last)[k + 1];
    }
    for (const auto& e : r.extremes)
      o << "," << e.max << "," << e.t_max << "," << e.min << "," << e.t_min;
    for (std::size_t k = 0; k < c.probes.size(); ++k)
      if (c.probes[k].has_reference) {
        o << ",";
        if (last && k + 1 < last->size()) o << (*last)[k + 1] - c.probes[k].reference;
      }
    o << "\n";
  }
  return o.str();
}

// convergence.csv: for every quantity the table holds per run (probe values, extremes, deposit
// fronts, failure angle), the observed order and Richardson extrapolate from the three finest
// spacings, and for probes with a reference the order fitted to |value - reference| over all rows.
std::string convergence_csv(const std::vector<Row>& rows, const Case& c, std::ostream* say) {
  struct Quantity {
    std::string name;
    std::vector<double> v;
    bool has_reference = false;
    double reference = 0;
  };
  std::vector<Quantity> qs;
  const RunResult& r0 = rows.front().r;
  for (std::size_t k = 0; k < r0.probe_names.size(); ++k) {
    Quantity q{r0.probe_names[k], {}, c.probes[k].has_reference, c.probes[k].reference};
    for (const auto& row : rows)
      q.v.push_back(row.r.probes.empty() ? NAN : row.r.probes.back()[k + 1]);
    qs.push_back(q);
  }
  for (std::size_t e = 0; e < r0.extremes.size(); ++e) {
    Quantity mx{r0.probe_names[r0.extremes[e].probe] + "_max", {}},
        mn{r0.probe_names[r0.extremes[e].probe] + "_min", {}};
    for (const auto& row : rows) {
      mx.v.push_back(row.r.extremes[e].max);
      mn.v.push_back(row.r.extremes[e].min);
    }
    qs.push_back(mx);
    qs.push_back(mn);
  }
  if (r0.soil > 0) {
    for (int f = 0; f < SoilReport::fronts; ++f) {
      Quantity q{SoilReport::deposit_names[f], {}};
      for (const auto& row : rows) q.v.push_back(row.r.deposit_front[f]);
      qs.push_back(q);
    }
    Quantity q{"failure_angle_deg", {}};
    for (const auto& row : rows) q.v.push_back(row.r.failure_angle_deg);
    qs.push_back(q);
  }
  std::vector<double> h;
  for (const auto& row : rows) h.push_back(row.dp);
  std::ostringstream o;
  o << "quantity,order,extrapolate,error_order\n" << std::setprecision(10);
  for (const auto& q : qs) {
    Richardson rich;
    if (rows.size() >= 3) {
      const std::size_t n = rows.size();
      const double hh[3] = {h[n - 3], h[n - 2], h[n - 1]},
                   ff[3] = {q.v[n - 3], q.v[n - 2], q.v[n - 1]};
      rich = richardson(hh, ff);
    }
    bool fit = false;
    double err_order = 0;
    if (q.has_reference) {
      std::vector<double> err;
      for (double v : q.v) err.push_back(v - q.reference);
      err_order = fitted_order(h, err, fit);
    }
    o << field(q.name) << ",";
    if (rich.ok)
      o << rich.order << "," << rich.extrapolate;
    else
      o << ",";
    o << ",";
    if (fit) o << err_order;
    o << "\n";
    if (say && (rich.ok || fit)) {
      *say << "geosph sweep: " << q.name << ":";
      if (rich.ok)
        *say << " observed order " << std::setprecision(3) << rich.order
             << ", Richardson extrapolate " << std::setprecision(6) << rich.extrapolate;
      if (fit)
        *say << (rich.ok ? ";" : "") << " error against the reference " << q.reference
             << " of order " << std::setprecision(3) << err_order;
      *say << "\n";
    }
  }
  return o.str();
}

}  // namespace

void parse_set_list(const std::string& spec, SweepOptions& opt) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set-list needs KEY=V1,V2,...; got '" + spec + "'");
  opt.key = spec.substr(0, eq);
  opt.values.clear();
  std::string rest = spec.substr(eq + 1), cur;
  for (std::size_t i = 0; i <= rest.size(); ++i) {
    if (i == rest.size() || rest[i] == ',') {
      if (cur.empty())
        throw InputError("--set-list " + opt.key + ": an empty value in '" + rest + "'");
      opt.values.push_back(cur);
      cur.clear();
    } else {
      cur += rest[i];
    }
  }
}

SweepResult run_sweep(const SweepOptions& opt) {
  if (opt.values.empty()) throw InputError("sweep: --set-list KEY=V1,V2,... is required");
  // Every case is loaded (and so checked) before the first run starts: a typo in the third
  // value must not surface after an hour of the first two.
  std::vector<Case> cases;
  for (const auto& v : opt.values) {
    std::vector<std::string> sets = opt.sets;
    sets.push_back(opt.key + "=" + v);
    try {
      cases.push_back(load_case(opt.case_file, sets));
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (sweep value " + opt.key + "=" + v + ")");
    }
  }
  fs::create_directories(opt.out_dir);
  const std::string csv = (fs::path(opt.out_dir) / "sweep.csv").string();
  const std::string png = (fs::path(opt.out_dir) / "sweep.png").string();
  fs::remove(csv);  // a stale table or plot of an earlier sweep must not pass for this one's
  fs::remove(png);
  fs::remove(fs::path(opt.out_dir) / "convergence.csv");
  SweepResult res;
  std::vector<Row> rows;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    RunOptions ro;
    ro.out_dir = (fs::path(opt.out_dir) / ("run_" + std::to_string(i + 1))).string();
    ro.quiet = true;
    if (!opt.quiet)
      std::cerr << "geosph sweep: " << opt.key << " = " << opt.values[i] << " (" << i + 1 << "/"
                << cases.size() << "), dp = " << cases[i].dp << " m -> " << ro.out_dir << "\n";
    Row row{opt.values[i], cases[i].dp, run_case(cases[i], ro)};
    if (row.r.status != 0) {
      res.status = row.r.status;
      break;
    }
    if (!opt.quiet)
      std::cerr << "geosph sweep:   " << row.r.particles << " particles, " << row.r.steps
                << " steps, " << std::setprecision(3) << row.r.wall_seconds << " s\n";
    rows.push_back(std::move(row));
    write_file_atomically(csv, sweep_csv(opt.key, rows, cases.front()));
    res.runs = int(rows.size());
  }
  if (res.status != 0 || rows.empty()) return res;
  write_file_atomically((fs::path(opt.out_dir) / "convergence.csv").string(),
                        convergence_csv(rows, cases.front(), opt.quiet ? nullptr : &std::cerr));
  // The plot is Python's (matplotlib); a machine without it still gets the table.
  const fs::path script = fs::path(GEOSPH_SOURCE_DIR) / "tools" / "plot_sweep.py";
  const std::string python = "/usr/bin/python3";
  if ((script.string() + csv).find('\'') != std::string::npos) {
    res.note = "sweep.png not written: a path holds a quote; run tools/plot_sweep.py by hand";
    return res;
  }
  if (!fs::exists(script) || !fs::exists(python)) {
    res.note =
        "sweep.png not written: " + (fs::exists(python) ? script.string() : python) + " not found";
    return res;
  }
  const std::string cmd = "'" + python + "' '" + script.string() + "' '" + csv + "' '" + png + "'";
  if (std::system(cmd.c_str()) == 0 && fs::exists(png))
    res.plotted = true;
  else
    res.note = "sweep.png not written: " + cmd + " failed (python3-matplotlib installed?)";
  return res;
}

}  // namespace geosph
