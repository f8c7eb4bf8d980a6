// The grain (DEM) part of a case: materials, contact laws per material pair, grain regions,
// analytic walls and the [dem] settings. Parsed by case/dem_case.cpp into Case::dem.
#pragma once
#include <string>
#include <vector>

namespace geosph {

struct GrainMaterialSpec {
  std::string name;
  double density = 0;    // kg/m^3
  double E = 0, nu = 0;  // Young's modulus (Pa), Poisson's ratio
  bool rigid = false;    // infinitely stiff (walls): adds nothing to 1/E* and 1/G*
};

enum class GrainNormal { Linear, Hertz };
enum class GrainTangential { None, Linear, Mindlin };
enum class GrainRolling { None, ConstantTorque, Epsd };

// [contacts.NAME]: the law between the materials it names (`between`), or, without `between`, the
// default for every pair not named elsewhere.
struct ContactSpec {
  std::string name;
  std::vector<std::string> between;  // two material names; empty = default
  GrainNormal normal = GrainNormal::Hertz;
  GrainTangential tangential = GrainTangential::Mindlin;
  GrainRolling rolling = GrainRolling::None;
  double restitution = 0.5;
  double friction = 0.5;             // Coulomb coefficient
  double rolling_friction = 0;       // mu_r: the rolling moment is capped at mu_r R* F_n
  double rolling_damping = 0.3;      // EPSD eta_r (Ai et al. 2011)
  double kn = 0;                     // linear: normal stiffness (N/m)
  double kt_over_kn = 2.0 / 7.0;     // linear: tangential stiffness ratio
  bool clip = false;                 // the normal force never pulls; restitution mapped to match
  double preparation_friction = -1;  // friction before [dem] preparation_end (< 0: `friction`)
};

// [geometry.NAME] with kind = "grains": a box of grains.
struct GrainRegionSpec {
  std::string name;
  int material = 0;
  std::vector<double> min, max;
  bool lattice = true;            // packing = "lattice" (cubic, spacing dp) or "random"
  long count = 0;                 // random: grains to insert
  unsigned seed = 1;              // random: generator seed
  std::vector<double> diameters;  // one: all alike; two with size_distribution = "uniform": range;
                                  // several with "list": drawn from the list
  bool uniform = false;
  std::vector<double> velocity;  // initial velocity of every grain (m/s)
  std::vector<double> spin;      // initial angular velocity (rad/s; 1 component in 2D, 3 in 3D)
};

// [geometry.NAME] with type = "plane": an analytic wall of the grains.
struct GrainWallSpec {
  std::string name;
  int material = 0;
  std::vector<double> point, normal, velocity;  // normal points into the grains (unit)
  int box_axis = -1,
      box_side = -1;  // a wall of the box specimen: its axis and side (0 low, 1 high)
};

// [geometry.NAME] with type = "box_walls": the walls of a box specimen, controlled per axis.
struct GrainBoxSpec {
  bool active = false;
  std::string name;
  int material = 0;
  std::vector<double> min, max;
  std::vector<int> mode;            // BoxControl::Mode per axis
  std::vector<double> stress;       // Pa, compressive positive
  std::vector<double> strain_rate;  // 1/s, positive shortens
  int shear_axis = -1;  // from [dem] preparation_end this axis runs at shear_strain_rate
  double shear_rate = 0;
  bool lateral_held = false;  // shear_lateral = "fixed": the other axes held during the shear
  double gain = 0.5;
  double max_speed = 0;  // m/s
};

struct DemSpec {
  bool active = false;  // the case holds grains
  std::vector<GrainMaterialSpec> materials;
  std::vector<ContactSpec> contacts;
  std::vector<GrainRegionSpec> regions;
  std::vector<GrainWallSpec> walls;
  GrainBoxSpec box;
  double preparation_end = 0;  // preparation_friction gives way to friction, the shear starts
  double dt = 0;               // fixed time step; 0 = dt_factor x the shortest contact time
  double dt_factor = 0.2;      // ... of the Rayleigh time (0.2 x: e.g. the usual 20 %)
  double skin = 0;             // Verlet skin (m); 0 = 0.1 x the largest diameter
  int contact_slots = 24;      // neighbour-table entries per grain
  double local_damping = 0;    // Cundall's non-viscous damping, 0 = off
};

}  // namespace geosph
