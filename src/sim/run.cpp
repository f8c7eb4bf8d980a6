#include "sim/run.hpp"

#include <unistd.h>

#include <Kokkos_Core.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "case/resolved_case.hpp"
#include "geosph_version.hpp"
#include "io/snapshot.hpp"
#include "io/text_files.hpp"
#include "sim/soil_report.hpp"
#include "sim/system.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;

namespace geosph {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string snapshot_name(int index) {
  std::ostringstream s;
  s << "particles_" << std::setw(6) << std::setfill('0') << index << ".h5";
  return s.str();
}

std::string format_seconds(double s) {
  std::ostringstream o;
  if (!std::isfinite(s)) return "?";
  if (s < 120)
    o << std::fixed << std::setprecision(0) << s << " s";
  else if (s < 7200)
    o << std::fixed << std::setprecision(1) << s / 60 << " min";
  else
    o << std::fixed << std::setprecision(1) << s / 3600 << " h";
  return o.str();
}

std::string probes_csv(const RunResult& r) {
  std::ostringstream o;
  o << "time";
  for (const auto& n : r.probe_names) o << "," << n;
  o << "\n" << std::setprecision(10);
  for (const auto& row : r.probes) {
    for (std::size_t k = 0; k < row.size(); ++k) o << (k ? "," : "") << row[k];
    o << "\n";
  }
  return o.str();
}

// Rows of an earlier probes.csv up to time t (a restart continues the same table).
std::vector<std::vector<double>> earlier_probes(const std::string& path, std::size_t cols,
                                                double t) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::atof(cell.c_str()));
    if (row.size() == cols && row[0] <= t + 1e-12) rows.push_back(row);
  }
  return rows;
}

// The run loop of a System<D>: whatever its stores hold, the loop is the same.
template <int D>
RunResult run_dim(const Case& c, const RunOptions& opt) {
  RunResult r;
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec)
    throw InputError(opt.out_dir + ": cannot create the output folder (" + ec.message() + ")");
  const fs::path out(opt.out_dir);

  System<D> sim(c);
  for (const auto& p : c.probes) r.probe_names.push_back(p.name);
  r.particles = sim.particles();
  r.walls = sim.walls();
  r.soil = sim.soil();
  r.fluid = sim.fluid();

  std::vector<XdmfEntry> index;
  int next_index = 0;
  if (!opt.restart.empty()) {
    const SnapshotData s = read_snapshot(opt.restart);
    sim.restore(s);
    next_index = s.index + 1;
    r.probes = earlier_probes((out / "probes.csv").string(), r.probe_names.size() + 1, s.time);
    const XdmfEntry shown = xdmf_entry("", sim.capture(s.index));  // the datasets this case shows
    for (int k = 0; k <= s.index; ++k) {  // keep the index of snapshots already in this folder
      double t = 0;
      std::size_t count = 0;
      bool soil = false;
      if (read_snapshot_header((out / snapshot_name(k)).string(), t, count, soil) && t <= s.time)
        index.push_back({snapshot_name(k), t, count, shown.datasets});
    }
  } else {
    for (const auto& e : fs::directory_iterator(out, ec)) {  // stale files of an earlier run
      const std::string name = e.path().filename().string();
      if ((name.rfind("particles_", 0) == 0 && name.size() > 3 &&
           name.substr(name.size() - 3) == ".h5") ||
          name == "particles.xdmf" || name == xdmf_vertex_file || name == "probes.csv" ||
          name == "summary.json" || name == "profile.csv")
        fs::remove(e.path(), ec);
    }
    sim.initialise();
  }

  // The resolved case, with what was derived and what built it.
  {
    DerivedValues d;
    sim.add_derived(d);
    d.add("version", std::string(GEOSPH_VERSION));
    d.add("backend", backend_name());
    d.add("precision", std::string(GEOSPH_PRECISION));
    write_file_atomically((out / "case.toml").string(), resolved_case_text(c, d));
  }

  auto write_snap = [&]() {
    const std::string name = snapshot_name(next_index);
    const SnapshotData data = sim.capture(next_index);
    write_snapshot((out / name).string(), data);
    if (r.soil > 0 && r.first_failure_angle_deg < 0) {
      const SoilReport rep = soil_report(c, data);
      if (rep.has_failure_surface) {
        r.first_failure_angle_deg = rep.failure_angle_deg;
        r.first_failure_time = sim.time();
      }
    }
    index.push_back(xdmf_entry(name, data));
    write_xdmf((out / "particles.xdmf").string(), index);
    write_file_atomically((out / "probes.csv").string(), probes_csv(r));
    r.last_snapshot = (out / name).string();
    ++next_index;
  };
  auto record_probes = [&]() {
    std::vector<double> row{sim.time()};
    for (double v : sim.probe_values()) row.push_back(v);
    r.probes.push_back(row);
  };

  if (opt.restart.empty()) {
    record_probes();
    write_snap();
  } else {
    r.last_snapshot = opt.restart;
  }
  double next_output = next_index * c.output_every;
  double next_probe = (std::floor(sim.time() / c.probe_every + 1e-9) + 1) * c.probe_every;

  if (!opt.quiet) {
    std::cerr << "geosph: " << sim.describe(opt.out_dir) << "\n";
    for (const std::string& w : sim.warnings())
      std::cerr << "geosph: warning: " << c.file << ": " << w << "\n";
  }
  const bool tty = !opt.quiet && ::isatty(2);
  const double t_start = sim.time();
  const long step_start = sim.step();
  const auto t0 = Clock::now();
  double io_seconds = 0, last_report = 0;
  // g_stop_signal is not reset here: a signal that came while this run set up (after a sweep's
  // previous run, before this loop) must stop it too (cli_sweep lost one that way).

  while (sim.time() < c.t_end - 1e-12 && !g_stop_signal) {
    const double dt = sim.next_dt();
    try {
      sim.advance(dt);
    } catch (const RunError& e) {
      write_file_atomically((out / "probes.csv").string(), probes_csv(r));
      throw RunError(std::string(e.what()) + "\nLast good snapshot: " + r.last_snapshot);
    }
    for (const EscapedParticle& e : sim.take_escaped()) {
      if (opt.quiet) continue;
      std::ostringstream l;
      l << (tty ? "\r\033[K" : "") << "geosph: t = " << e.time << " s: a "
        << (e.kind == Kind::Soil ? "soil" : "fluid") << " particle left the domain at x = (";
      for (int a = 0; a < D; ++a) l << (a ? ", " : "") << e.x[a];
      l << "), v = (";
      for (int a = 0; a < D; ++a) l << (a ? ", " : "") << e.v[a];
      l << "), rho = " << e.rho << ": removed (" << sim.escaped_soil() + sim.escaped_fluid()
        << " so far; [domain] escaped = \"stop\" stops instead)\n";
      std::cerr << l.str();
    }
    if (sim.time() >= next_probe - 1e-12) {
      record_probes();
      while (next_probe <= sim.time() + 1e-12) next_probe += c.probe_every;
    }
    if (sim.time() >= next_output - 1e-12 || sim.time() >= c.t_end - 1e-12) {
      const auto tio = Clock::now();
      write_snap();
      while (next_output <= sim.time() + 1e-12) next_output += c.output_every;
      io_seconds += seconds_since(tio);
    }
    const double wall = seconds_since(t0);
    if (!opt.quiet && (wall - last_report > (tty ? 0.25 : 10.0))) {
      last_report = wall;
      const double loop = wall - io_seconds;
      const double rate = loop > 0 ? double(sim.particles()) * (sim.step() - step_start) / loop : 0;
      const double eta = (c.t_end - sim.time()) / std::max(sim.time() - t_start, 1e-30) * wall;
      std::ostringstream line;
      line << "t = " << std::setprecision(4) << std::fixed << sim.time() << " / " << c.t_end
           << " s  step " << sim.step() << "  dt " << std::scientific << std::setprecision(2) << dt
           << "  " << std::fixed << std::setprecision(2) << rate / 1e6
           << " M particle-steps/s  ETA " << format_seconds(eta);
      if (tty)
        std::cerr << "\r" << line.str() << "\033[K" << std::flush;
      else
        std::cerr << line.str() << "\n";
    }
  }
  if (tty) std::cerr << "\n";

  const double wall = seconds_since(t0);
  r.steps = sim.step() - step_start;
  r.time = sim.time();
  r.wall_seconds = wall - io_seconds;
  r.particle_steps_per_second =
      r.wall_seconds > 0 ? double(sim.particles()) * r.steps / r.wall_seconds : 0;
  if (g_stop_signal) {
    r.status = 128 + int(g_stop_signal);
    if (r.last_snapshot.empty() || index.empty() || index.back().time != sim.time()) write_snap();
  }
  write_file_atomically((out / "probes.csv").string(), probes_csv(r));
  if (r.soil > 0) {
    const SoilReport rep = soil_report(c, sim.capture(0));
    write_file_atomically((out / "profile.csv").string(), rep.profile_csv);
    r.failure_angle_deg = rep.has_failure_surface ? rep.failure_angle_deg : -1;
    for (int f = 0; f < SoilReport::fronts; ++f) r.deposit_front[f] = rep.deposit_front[f];
    if (!opt.quiet) {
      std::cerr << "geosph: at the end, " << rep.message << "; final profile in profile.csv\n";
      if (r.first_failure_angle_deg >= 0) {
        std::ostringstream l;  // its own stream: fixed/precision must not stick to std::cerr
        l << "geosph: first failure (snapshot at t = " << r.first_failure_time
          << " s): failure surface at " << std::fixed << std::setprecision(1)
          << r.first_failure_angle_deg << " deg from the horizontal\n";
        std::cerr << l.str();
      }
    }
  }

  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    if (!c.probes[k].extremes || r.probes.empty()) continue;
    RunResult::Extreme e;
    e.probe = int(k);
    e.max = -std::numeric_limits<double>::infinity();
    e.min = std::numeric_limits<double>::infinity();
    for (const auto& row : r.probes) {
      const double v = row[k + 1];
      if (v > e.max) {
        e.max = v;
        e.t_max = row[0];
      }
      if (v < e.min) {
        e.min = v;
        e.t_min = row[0];
      }
    }
    r.extremes.push_back(e);
  }

  std::ostringstream j;
  j << std::setprecision(10) << "{\n"
    << "  \"case\": \"" << json_escape(c.file) << "\",\n"
    << "  \"status\": \"" << (r.status ? "interrupted" : "finished") << "\",\n"
    << "  \"particles\": " << sim.particles() << ",\n";
  j << sim.summary_json();
  j << "  \"steps\": " << r.steps << ",\n"
    << "  \"time\": " << r.time << ",\n"
    << "  \"wall_seconds\": " << r.wall_seconds << ",\n"
    << "  \"particle_steps_per_second\": " << r.particle_steps_per_second << ",\n";
  if (r.soil > 0) {
    j << "  \"failure_angle_deg\": " << r.failure_angle_deg << ",\n"
      << "  \"first_failure_angle_deg\": " << r.first_failure_angle_deg << ",\n"
      << "  \"first_failure_time\": " << r.first_failure_time << ",\n";
    for (int f = 0; f < SoilReport::fronts; ++f)
      j << "  \"" << SoilReport::deposit_names[f] << "\": " << r.deposit_front[f] << ",\n";
  }
  if (!r.extremes.empty()) {
    j << "  \"probe_extremes\": {";
    for (std::size_t k = 0; k < r.extremes.size(); ++k) {
      const RunResult::Extreme& e = r.extremes[k];
      j << (k ? ", " : "") << "\"" << json_escape(r.probe_names[e.probe])
        << "\": {\"max\": " << e.max << ", \"t_max\": " << e.t_max << ", \"min\": " << e.min
        << ", \"t_min\": " << e.t_min << "}";
    }
    j << "},\n";
  }
  j << "  \"threads\": " << backend_threads() << ",\n"
    << "  \"backend\": \"" << backend_name() << "\",\n"
    << "  \"precision\": \"" << GEOSPH_PRECISION << "\",\n"
    << "  \"version\": \"" << GEOSPH_VERSION << "\"\n}\n";
  write_file_atomically((out / "summary.json").string(), j.str());
  return r;
}

// `geosph check`: counts, the first time step and a cost estimate from a few real steps after a
// warm-up one (the set-up, first touch of memory and the first neighbour build made a single
// timed step several times too slow).
template <int D>
std::string check_dim(const Case& c) {
  System<D> sim(c);
  sim.initialise();
  const double dt = sim.next_dt();
  const double steps = std::ceil(c.t_end / dt);
  sim.advance(sim.next_dt());
  const int timed = sim.has_grains() ? 20 : 5;
  const auto t0 = Clock::now();
  for (int k = 0; k < timed; ++k) sim.advance(sim.next_dt());
  const double per_step = seconds_since(t0) / timed;
  std::ostringstream o;
  o << c.file << ": " << D << "D, ";
  if (sim.has_sph())
    o << "dp = " << c.dp << " m, h = " << sim.smoothing_length() << " m\n"
      << "particles: " << sim.particles() << " (wall " << sim.walls() << ", soil " << sim.soil()
      << ", fluid " << sim.fluid() << ")\n"
      << "speed of sound (largest of fluid c0 and soil P-wave): " << sim.sound_speed() << " m/s\n"
      << "first dt: " << std::scientific << std::setprecision(3) << dt << " s\n"
      << std::defaultfloat;
  if (sim.has_grains())
    o << sim.owned().grain << " grains\n"
      << "time step: " << std::scientific << std::setprecision(3) << dt << " s ("
      << std::defaultfloat << dt / sim.grain_critical_time() << " x the Rayleigh time "
      << sim.grain_critical_time() << " s), skin " << sim.grain_skin() << " m\n";
  o << "estimated cost: about " << steps << " steps, " << std::setprecision(3)
    << steps * sim.particles() << " particle-steps, roughly " << format_seconds(steps * per_step)
    << " on " << backend_threads() << " " << backend_name() << " thread(s) (from " << timed
    << " timed steps"
    << (sim.has_sph() ? "; dt shrinks as the flow speeds up, output adds to it" : "") << ")\n";
  return o.str();
}

}  // namespace

std::string backend_name() { return Kokkos::DefaultExecutionSpace::name(); }
int backend_threads() { return Kokkos::DefaultExecutionSpace().concurrency(); }

void install_stop_handlers() {
  g_stop_signal = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

RunResult run_case(const Case& c, const RunOptions& opt) {
  return c.dimension == 2 ? run_dim<2>(c, opt) : run_dim<3>(c, opt);
}

std::string check_case(const Case& c) {
  return c.dimension == 2 ? check_dim<2>(c) : check_dim<3>(c);
}

}  // namespace geosph
