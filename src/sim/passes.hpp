// What each pass of the step reads and writes, field by field (as LAMMPS KOKKOS's datamask_read /
// datamask_modify): the table beside the step (step.cpp). It is what a halo exchange will send
// (the reads of the passes after it), what a GPU keeps resident, and what the debug presets check:
// with GEOSPH_CHECK_PASSES, every field outside a pass's write set must hold the same bits after
// the pass as before it (sim/pass_check.hpp), on every shipped case's first steps
// (tests/unit/test_pass_fields.cpp). A pass that writes a field it does not declare fails there.
#pragma once
#include <cstdint>

namespace geosph {

using FieldMask = std::uint64_t;

// SPH particle fields (kernels/core/particles.hpp), one bit each; particle_field_labels names them
// by their View labels, in this order.
namespace pf {
enum : FieldMask {
  x = 1ull << 0,
  v = 1ull << 1,
  a = 1ull << 2,
  vg = 1ull << 3,
  x0 = 1ull << 4,
  v0 = 1ull << 5,
  rho0 = 1ull << 6,
  m = 1ull << 7,
  rho = 1ull << 8,
  drho = 1ull << 9,
  p = 1ull << 10,
  mat = 1ull << 11,
  kind = 1ull << 12,
  x_list = 1ull << 13,
  sigma = 1ull << 14,
  sigma0 = 1ull << 15,
  dsigma = 1ull << 16,
  R = 1ull << 17,
  eps_p = 1ull << 18,
  deps_p = 1ull << 19,
  vol = 1ull << 20,
  X = 1ull << 21,
  wall_fn = 1ull << 22,
  wall_n = 1ull << 23,
  wall_near = 1ull << 24,
  friction_load = 1ull << 25,
  porosity = 1ull << 26,
  vg_soil = 1ull << 27,
  wet = 1ull << 28,
  coupling_force = 1ull << 29,
  water_weight = 1ull << 30,
  grad_p = 1ull << 31,
  all = (1ull << 32) - 1
};
}  // namespace pf
inline constexpr const char* particle_field_labels[] = {"geosph::x",
                                                        "geosph::v",
                                                        "geosph::a",
                                                        "geosph::vg",
                                                        "geosph::x0",
                                                        "geosph::v0",
                                                        "geosph::rho0",
                                                        "geosph::m",
                                                        "geosph::rho",
                                                        "geosph::drho",
                                                        "geosph::p",
                                                        "geosph::mat",
                                                        "geosph::kind",
                                                        "geosph::x_list",
                                                        "geosph::sigma",
                                                        "geosph::sigma0",
                                                        "geosph::dsigma",
                                                        "geosph::R",
                                                        "geosph::eps_p",
                                                        "geosph::deps_p",
                                                        "geosph::vol",
                                                        "geosph::X",
                                                        "geosph::wall_fn",
                                                        "geosph::wall_n",
                                                        "geosph::wall_near",
                                                        "geosph::friction_load",
                                                        "geosph::porosity",
                                                        "geosph::vg_soil",
                                                        "geosph::wet",
                                                        "geosph::coupling_force",
                                                        "geosph::water_weight",
                                                        "geosph::grad_p"};

// Grain fields (kernels/dem/grains.hpp), likewise.
namespace gf {
enum : FieldMask {
  x = 1ull << 0,
  v = 1ull << 1,
  w = 1ull << 2,
  f = 1ull << 3,
  tq = 1ull << 4,
  radius = 1ull << 5,
  m = 1ull << 6,
  inertia = 1ull << 7,
  mat = 1ull << 8,
  id = 1ull << 9,
  x_ref = 1ull << 10,
  nn = 1ull << 11,
  nbr = 1ull << 12,
  nbr_id = 1ull << 13,
  hist_t = 1ull << 14,
  hist_r = 1ull << 15,
  wall_t = 1ull << 16,
  wall_r = 1ull << 17,
  pair_of = 1ull << 18,
  first_upper = 1ull << 19,
  all = (1ull << 20) - 1
};
}  // namespace gf
inline constexpr const char* grain_field_labels[] = {
    "geosph::dem::x",       "geosph::dem::v",          "geosph::dem::w",
    "geosph::dem::f",       "geosph::dem::tq",         "geosph::dem::radius",
    "geosph::dem::m",       "geosph::dem::inertia",    "geosph::dem::mat",
    "geosph::dem::id",      "geosph::dem::x_ref",      "geosph::dem::nn",
    "geosph::dem::nbr",     "geosph::dem::nbr_id",     "geosph::dem::hist_t",
    "geosph::dem::hist_r",  "geosph::dem::wall_t",     "geosph::dem::wall_r",
    "geosph::dem::pair_of", "geosph::dem::first_upper"};

struct Pass {
  const char* name;
  FieldMask reads, writes;  // SPH particle fields
  FieldMask grain_reads = 0, grain_writes = 0;
};

// The passes of the step, in the step's order (step.cpp). Reads list what the pass's kernels
// load; writes what they store (for any particle in the pass's range).
namespace passes {
using namespace pf;
constexpr FieldMask state = x | v | rho | p | sigma | eps_p;  // what a step carries forward
constexpr Pass reorder{"reorder_by_cell", all, all};
constexpr Pass hold_soil_start{"hold_soil_start", x | v | rho | sigma, x0 | v0 | rho0 | sigma0};
constexpr Pass predict{"predict", state | a | drho | dsigma | deps_p | mat | kind | porosity,
                       state | x0 | v0 | rho0 | sigma0};
constexpr Pass move_walls{"move_walls", x | x0 | v | a | mat | kind, x | x0 | v | a};
constexpr Pass neighbours{"neighbours", x | x_list | mat | kind, x_list};
constexpr Pass porosity_pass{"porosity", x | m | rho | p | mat | kind | porosity,
                             pf::porosity | wet | p};
constexpr Pass wall_state{"extrapolate_wall_state",
                          x | v | a | m | rho | p | sigma | mat | kind | porosity | wet,
                          rho | p | vg | sigma | vg_soil};
constexpr Pass artificial_stress{"artificial_stress", sigma | rho | mat | kind, R};
constexpr Pass fluid_rates{"fluid_rates", x | v | vg | m | rho | p | mat | kind | porosity,
                           drho | a | grad_p};
constexpr Pass soil_rates{
    "soil_rates", x | v | vg_soil | m | rho | p | sigma | R | mat | kind | friction_load,
    drho | a | dsigma | deps_p | vol | wall_fn | wall_n | wall_near | friction_load};
constexpr Pass interaction{"interaction",
                           x | v | v0 | m | rho | p | mat | kind | porosity | wet | grad_p | a,
                           a | coupling_force | water_weight};
constexpr Pass held_coupling{"held_coupling_force", coupling_force | m | mat | kind | a, a};
constexpr Pass wall_friction{
    "soil_wall_friction", a | v | wall_fn | wall_n | wall_near | friction_load, a | friction_load};
constexpr Pass correct{
    "correct", state | x0 | v0 | rho0 | sigma0 | a | drho | dsigma | deps_p | mat | kind | porosity,
    state};
constexpr Pass finish{"check_state", x | v | a | rho | x_list | kind, 0};
constexpr Pass remove_escaped{"remove_escaped", all, all};
constexpr Pass fill_pores{"fill_pores", x | m | rho | p | mat | kind | porosity,
                          m | rho | pf::porosity | wet | p};
constexpr Pass fluid_pressure{"fluid_pressure", rho | mat | kind | porosity, p};

// grains: velocity Verlet
constexpr Pass kick_drift{"kick_drift", 0, 0,
                          gf::x | gf::v | gf::w | gf::f | gf::tq | gf::m | gf::inertia,
                          gf::x | gf::v | gf::w};
constexpr Pass grain_table{"grain_table", 0, 0, gf::all,
                           gf::x_ref | gf::nn | gf::nbr | gf::nbr_id | gf::hist_t | gf::hist_r |
                               gf::pair_of | gf::first_upper};
constexpr Pass grain_forces{"grain_forces", 0, 0, gf::all,
                            gf::f | gf::tq | gf::hist_t | gf::hist_r | gf::wall_t | gf::wall_r};
constexpr Pass kick{"kick", 0, 0, gf::v | gf::w | gf::f | gf::tq | gf::m | gf::inertia,
                    gf::v | gf::w};
constexpr Pass servo_walls{"control_walls", 0, 0, gf::x | gf::v | gf::radius | gf::m | gf::mat, 0};
}  // namespace passes

}  // namespace geosph
