// A case, parsed once from TOML into typed structs. Strings stop here: the solver sees enums,
// indices and numbers. Every value read (defaults included) is echoed into `resolved`, which
// the run writes to its output folder as case.toml.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace geosph {

struct FluidSpec {
  std::string name;
  double density = 1000;  // rho0, kg/m^3
  double c0 = 0;          // speed of sound, m/s; 0 = 10 x the expected maximum speed
  double gamma = 7;
};

struct WallSpec {
  std::string name;
  bool no_slip = true;
  int fluid = 0;  // index into fluids: the EOS that turns wall pressure into density
};

struct RegionSpec {
  std::string name;
  std::string type;        // box | polygon | tank
  bool is_wall = false;    // kind of the particles it makes
  int material = 0;        // index into fluids or walls
  std::vector<double> min, max;                    // box, tank (tank: the interior)
  std::vector<std::array<double, 2>> points;       // polygon (2D)
  bool open_top = true;    // tank
  int layers = 0;          // tank: wall layers, 0 = enough to fill the kernel support
  bool hydrostatic = true; // fluid: initial density from the hydrostatic pressure
};

enum class ProbeType { Pressure, Surface, Front };

struct ProbeSpec {
  std::string name;
  ProbeType type = ProbeType::Pressure;
  std::vector<double> point;  // pressure
  double x = 0;               // surface: horizontal position
};

struct Case {
  std::string file;  // where it was read from
  int dimension = 2;
  double dp = 0;
  // [sph]
  std::string kernel = "wendland";
  double h_over_dp = 1.3;
  double alpha = 0.1, beta = 0.0;
  std::string diffusion = "fourtakas";
  double delta = 0.1;
  double cfl = 0.25;
  int reorder_every = 20;
  std::vector<double> gravity;
  // [time]
  double t_end = 0, output_every = 0, probe_every = 0, dt_max = 0;
  // [domain]
  std::vector<double> domain_min, domain_max;
  std::vector<bool> periodic;
  // [materials.*], [geometry.*], [probes.*]
  std::vector<FluidSpec> fluids;
  std::vector<WallSpec> walls;
  std::vector<RegionSpec> regions;
  std::vector<ProbeSpec> probes;

  toml::table resolved;
};

// Reads `path`, applies the `--set key=value` overrides, validates. Throws InputError that names
// the file, the line and the key.
Case load_case(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace geosph
