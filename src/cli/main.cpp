// geosph: the command line.
//   geosph run CASE [--set KEY=VALUE]... [--out DIR] [--num-threads N] [--restart SNAPSHOT]
//   [--quiet] geosph check CASE [--set KEY=VALUE]... geosph sweep CASE --set-list KEY=V1,V2,...
//   [--set KEY=VALUE]... [--out DIR] [--num-threads N] geosph --version
// Exit status: 0 done, 1 bad input, 2 bad usage, 3 the run failed, 128+signal when interrupted.
#include <unistd.h>

#include <Kokkos_Core.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geosph_version.hpp"
#include "sim/run.hpp"
#include "sim/sweep.hpp"
#include "util/error.hpp"

namespace {

const char* usage =
    "usage: geosph run CASE [--set KEY=VALUE]... [--out DIR] [--num-threads N] [--restart "
    "SNAPSHOT] [--quiet]\n"
    "       geosph check CASE [--set KEY=VALUE]...\n"
    "       geosph sweep CASE --set-list KEY=V1,V2,... [--set KEY=VALUE]... [--out DIR] "
    "[--num-threads N] [--quiet]\n"
    "       geosph --version\n";

struct Args {
  std::string command, case_file, out, restart, set_list;
  std::vector<std::string> sets, kokkos;
  int threads = 0;
  bool quiet = false;
};

[[noreturn]] void usage_error(const std::string& why) {
  std::cerr << "geosph: " << why << "\n" << usage;
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> v(argv + 1, argv + argc);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string& s = v[i];
    auto value = [&](const char* name) {
      if (i + 1 >= v.size()) usage_error(std::string(name) + " needs a value");
      return v[++i];
    };
    if (s == "--version" || s == "-V")
      a.command = "version";
    else if (s == "--help" || s == "-h") {
      std::cout << usage;
      std::exit(0);
    } else if (s == "--set")
      a.sets.push_back(value("--set"));
    else if (s.rfind("--set=", 0) == 0)
      a.sets.push_back(s.substr(6));
    else if (s == "--set-list") {
      if (!a.set_list.empty()) usage_error("--set-list given twice (one swept key per sweep)");
      a.set_list = value("--set-list");
    } else if (s == "--out")
      a.out = value("--out");
    else if (s == "--restart")
      a.restart = value("--restart");
    else if (s == "--quiet")
      a.quiet = true;
    else if (s == "--num-threads") {
      const std::string n = value("--num-threads");
      char* end = nullptr;
      const long t = std::strtol(n.c_str(), &end, 10);
      if (*end || t < 1) usage_error("--num-threads must be a whole number >= 1, not '" + n + "'");
      a.threads = int(t);
    } else if (s.rfind("--kokkos-", 0) == 0)
      a.kokkos.push_back(s);  // passed on to Kokkos
    else if (s.rfind("--", 0) == 0)
      usage_error("unknown option '" + s + "'");
    else if (a.command.empty())
      a.command = s;
    else if (a.case_file.empty())
      a.case_file = s;
    else
      usage_error("unexpected argument '" + s + "'");
  }
  if (a.command.empty()) usage_error("no command");
  if (a.command != "version" && a.command != "run" && a.command != "check" && a.command != "sweep")
    usage_error("unknown command '" + a.command + "'");
  if (a.command == "sweep" && a.set_list.empty())
    usage_error("sweep needs --set-list KEY=V1,V2,...");
  if (a.command != "sweep" && !a.set_list.empty()) usage_error("--set-list belongs to sweep");
  if (a.command == "sweep" && !a.restart.empty()) usage_error("sweep does not take --restart");
  if (a.command != "version" && a.case_file.empty()) usage_error(a.command + " needs a CASE file");
  return a;
}

// --out, or runs/<case name><suffix>/
std::string out_dir(const Args& a, const std::string& suffix) {
  return a.out.empty() ? "runs/" + std::filesystem::path(a.case_file).stem().string() + suffix
                       : a.out;
}

}  // namespace

// The OpenMP runtime reads OMP_PROC_BIND and OMP_PLACES as it loads, before main: to supply the
// thread placement that Kokkos asks for (spread threads, one a core) when the user set neither,
// the binary sets them and executes itself again, once (both are set the second time). Only an
// OpenMP build does; a user's own choice is never overridden.
static void reexec_with_thread_placement(char** argv) {
#if defined(KOKKOS_ENABLE_OPENMP)
  if (std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES")) return;
  setenv("OMP_PROC_BIND", "spread", 0);
  setenv("OMP_PLACES", "threads", 0);
  execv("/proc/self/exe", argv);  // returns only on failure: go on unbound (Kokkos warns)
#else
  (void)argv;
#endif
}

int main(int argc, char** argv) {
  reexec_with_thread_placement(argv);
  const Args args = parse(argc, argv);
  // Kokkos sees only its own --kokkos-* flags; the thread count goes through its environment
  // variable, which Kokkos 3.4 and 4.x both read.
  if (args.threads > 0) setenv("KOKKOS_NUM_THREADS", std::to_string(args.threads).c_str(), 1);
  std::vector<char*> kargv{argv[0]};
  for (const auto& k : args.kokkos) kargv.push_back(const_cast<char*>(k.c_str()));
  int kargc = int(kargv.size());
  kargv.push_back(nullptr);
  Kokkos::ScopeGuard guard(kargc, kargv.data());

  if (args.command == "version") {
    std::cout << "geosph " << GEOSPH_VERSION << "\n"
              << "Kokkos " << KOKKOS_VERSION / 10000 << "." << KOKKOS_VERSION / 100 % 100 << "."
              << KOKKOS_VERSION % 100 << ", backend " << geosph::backend_name() << " ("
              << geosph::backend_threads() << " threads), precision " << GEOSPH_PRECISION << "\n";
    return 0;
  }
  try {
    if (args.command == "sweep") {
      geosph::SweepOptions so;
      so.case_file = args.case_file;
      so.sets = args.sets;
      geosph::parse_set_list(args.set_list, so);
      so.out_dir = out_dir(args, "_sweep");
      so.quiet = args.quiet;
      geosph::install_stop_handlers();
      const geosph::SweepResult r = geosph::run_sweep(so);
      if (r.status != 0) {
        if (r.runs > 0)
          std::cerr << "geosph sweep: interrupted; " << r.runs << " finished run(s) in "
                    << so.out_dir << "/sweep.csv\n";
        else
          std::cerr << "geosph sweep: interrupted before the first run finished; no sweep.csv\n";
        return r.status;
      }
      if (!r.note.empty()) std::cerr << "geosph sweep: " << r.note << "\n";
      if (!args.quiet)
        std::cerr << "geosph sweep: " << r.runs << " runs; table in " << so.out_dir << "/sweep.csv"
                  << (r.plotted ? ", plot in " + so.out_dir + "/sweep.png" : std::string()) << "\n";
      return 0;
    }
    const geosph::Case c = geosph::load_case(args.case_file, args.sets);
    if (args.command == "check") {
      std::cout << geosph::check_case(c);
      return 0;
    }
    geosph::RunOptions opt;
    opt.out_dir = out_dir(args, "");
    opt.restart = args.restart;
    opt.quiet = args.quiet;
    geosph::install_stop_handlers();
    const geosph::RunResult r = geosph::run_case(c, opt);
    if (r.status != 0) {
      std::cerr << "geosph: interrupted at t = " << r.time << " s; state saved in "
                << r.last_snapshot << "\ncontinue with: geosph run " << args.case_file;
      for (const auto& s : args.sets) std::cerr << " --set " << s;
      std::cerr << " --out " << opt.out_dir << " --restart " << r.last_snapshot << "\n";
      return r.status;
    }
    if (!args.quiet)
      std::cerr << "geosph: done, t = " << r.time << " s, " << r.steps << " steps, "
                << r.particle_steps_per_second / 1e6 << " M particle-steps/s; output in "
                << opt.out_dir << "\n";
    return 0;
  } catch (const geosph::InputError& e) {
    std::cerr << "geosph: error: " << e.what() << "\n";
    return 1;
  } catch (const geosph::RunError& e) {
    std::cerr << "geosph: run failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "geosph: error: " << e.what() << "\n";
    return 1;
  }
}
