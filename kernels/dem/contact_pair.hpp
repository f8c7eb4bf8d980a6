// One contact between body a and body b (a grain, or a grain and a wall), composed from the
// normal, tangential and rolling parts of its law. The caller orders the pair canonically (lower
// persistent id first) so both grains of a pair, each evaluating it for itself in a gather,
// compute the same numbers bit for bit and keep identical copies of the history.
// Geometry: n is the unit vector from a to b, delta the overlap, la and lb the distances from the
// centres to the contact point (lever arms of the torques).
#pragma once
#include "dem/contact_law.hpp"
#include "dem/normal_force.hpp"
#include "dem/rolling_resistance.hpp"
#include "dem/tangential_force.hpp"
#include "dem/vec3.hpp"

namespace geosph {

struct PairBody {
  Vec3 v, w;  // velocity, angular velocity
};

struct PairForces {
  Vec3 F_a;       // force on a (b takes -F_a)
  Vec3 T_a, T_b;  // torques on a and on b about their centres
  Real Fn;        // normal force (for probes and the force network)
};

// R, m: effective radius and mass of the pair; Ia, Ib: the bodies' moments of inertia about their
// contact points (the rolling inertia is their harmonic sum; Ib = 0 for a wall). xi and Mr: the
// contact's tangential displacement and rolling moment, updated in place.
KOKKOS_FORCEINLINE_FUNCTION PairForces contact_pair(const ContactLaw& law, const Vec3& n,
                                                    Real delta, Real la, Real lb, Real R, Real m,
                                                    Real Ia, Real Ib, const PairBody& a,
                                                    const PairBody& b, Vec3& xi, Vec3& Mr,
                                                    Real dt) {
  const Vec3 v_ab = a.v - b.v + cross(a.w, la * n) + cross(b.w, lb * n);
  const Real vn = dot(v_ab, n);
  const Vec3 vt = v_ab - vn * n;
  const NormalForce N = normal_force(law, delta, vn, R, m);
  const Vec3 Ft = tangential_force(law, xi, n, vt, N, dt);
  PairForces r;
  r.Fn = N.F;
  r.F_a = Ft - N.F * n;
  r.T_a = cross(la * n, Ft);
  r.T_b = cross(lb * n, Ft);
  if (law.rolling != RollingModel::None) {
    const Vec3 w_rel = a.w - b.w;
    const Vec3 w_roll = w_rel - dot(w_rel, n) * n;
    const Real Ir = Ib > Real(0) ? Ia * Ib / (Ia + Ib) : Ia;
    const Vec3 M = rolling_moment(law, Mr, n, w_roll, N.F, N.S, R, Ir, dt);
    r.T_a += M;
    r.T_b -= M;
  }
  return r;
}

}  // namespace geosph
