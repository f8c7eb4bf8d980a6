// A contact law between two grain materials (or a grain material and a wall), composed from parts
// chosen per material pair in the case: normal (linear spring-dashpot or Hertz), tangential
// (spring with a Coulomb cap: linear, or Mindlin 8 G* a), rolling resistance (constant torque,
// type A, or elastic-plastic spring-dashpot, type C / EPSD). The host fills it
// (src/dem/contact_table.cpp); kernels read it from a small table indexed by material pair.
#pragma once
#include <type_traits>

#include "core/real.hpp"

namespace geosph {

enum class NormalModel : int { Linear = 0, Hertz = 1 };
enum class TangentialModel : int { None = 0, Spring = 1 };
enum class RollingModel : int { None = 0, ConstantTorque = 1, Epsd = 2 };

struct ContactLaw {
  NormalModel normal = NormalModel::Hertz;
  TangentialModel tangential = TangentialModel::Spring;
  RollingModel rolling = RollingModel::None;
  Real E_star = 0;  // Hertz: 1/E* = sum (1 - nu^2) / E
  Real G_star = 0;  // Mindlin: 1/G* = sum 2 (2 - nu)(1 + nu) / E
  Real kn = 0;      // linear normal spring (N/m)
  // Damping ratios from the restitution coefficient (normal, tangential): the dashpot is
  // 2 sqrt(5/6) beta sqrt(S m*) for Hertz (S the tangent stiffness; Tsuji et al. 1992, exact for
  // Hertz as Antypov & Elliott 2011 show) and 2 beta sqrt(k m*) for linear springs.
  Real beta_n = 0, beta_t = 0;
  Real kt_over_S =
      0;  // tangential over normal tangent stiffness: 4 G*/E* (Mindlin), kt/kn (linear)
  Real sqrt_kt_over_S =
      0;           // its square root (the tangential dashpot from the normal one's sqrt(S m))
  Real mu = 0;     // Coulomb friction coefficient
  Real mu_r = 0;   // rolling friction: the moment is capped at mu_r R* F_n (dimensionless)
  Real eta_r = 0;  // EPSD viscous damping ratio
  int clip = 0;    // 1: the normal force never pulls (F_n >= 0)
};

static_assert(std::is_trivially_copyable<ContactLaw>::value,
              "ContactLaw must be trivially copyable");

// A plane wall of the grains: a point on it (state: it moves with velocity u, prescribed or set
// by a servo), its unit normal into the grains. Its law with grain material m is
// wall_laws(k * materials + m) for wall k.
struct WallPlane {
  Real p[3] = {0, 0, 0};
  Real n[3] = {0, 0, 0};
  Real u[3] = {0, 0, 0};
};

// Walls of a box specimen (lab tests), controlled per axis: held, a servo to a normal stress
// (the gain from the contact stiffness on the wall, as Yade's triaxial controller), or a strain
// rate; from shear_start one axis switches to the shear strain rate (and the others, optionally, to
// held: one-dimensional compression). Stresses compressive positive.
struct BoxControl {
  enum Mode : int { Held = 0, Stress = 1, StrainRate = 2 };
  int wall[3][2] = {{-1, -1}, {-1, -1}, {-1, -1}};  // walls (low, high side) of each axis
  int mode[3] = {0, 0, 0};
  Real stress[3] = {0, 0, 0};       // servo targets (Pa)
  Real strain_rate[3] = {0, 0, 0};  // 1/s, positive shortens the axis
  int shear_axis = -1;
  Real shear_rate = 0, shear_start = 0;
  int lateral_held =
      0;               // 1: from shear_start the other axes are held (one-dimensional compression)
  Real gain = 0.5;     // fraction of the force error the servo removes in a step
  Real max_speed = 0;  // cap on a servo wall's speed (m/s)
  Real depth = 1;      // 2D: out-of-plane thickness of the disks (m)
};

static_assert(std::is_trivially_copyable<WallPlane>::value, "WallPlane must be trivially copyable");

}  // namespace geosph
