// The contact-force gather: each grain sums its contacts with grains (its neighbour table) and
// walls, plus gravity, and writes only itself. A pair is evaluated by both of its grains, each in
// the pair's canonical order (lower id as body a), so forces are equal and opposite to the bit
// and the two history copies stay identical; no atomics, the same on any thread count.
#include "dem/contact_pair.hpp"
#include "dem/dem_kernels.hpp"

namespace geosph {

namespace {

template <int D>
struct GrainForceGather {
  Grains<D> G;
  DemParams p;
  Real dt;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Vec3 xi = load3<D>(G.x, i);
    const PairBody bi{load3<D>(G.v, i), load_spin<D>(G.w, i)};
    const Real ri = G.radius(i), mi = G.m(i), Ii = G.inertia(i) + G.m(i) * ri * ri;
    const int idi = G.id(i), mati = G.mat(i);
    Vec3 F = vec3(mi * p.gravity[0], mi * p.gravity[1], mi * p.gravity[2]);
    Vec3 T = Vec3::zero();
    const int nn = G.nn(i);
    for (int s = 0; s < nn; ++s) {
      const int j = G.nbr(i, s);
      Vec3 d = load3<D>(G.x, j) - xi;  // i -> j
      p.minimum_image(d, D);
      const Real rj = G.radius(j);
      const Real dist2 = dot(d, d);
      const Real reach = ri + rj;
      Vec3 xi_h = load3<D>(G.hist_t, i, s * D);
      Vec3 Mr_h = load_spin<D>(G.hist_r, i, s * Grains<D>::W);
      if (dist2 >= reach * reach) {  // not touching: the contact's history is forgotten
        if (dot(xi_h, xi_h) + dot(Mr_h, Mr_h) > Real(0)) {
          store3<D>(G.hist_t, i, Vec3::zero(), s * D);
          store_spin<D>(G.hist_r, i, Vec3::zero(), s * Grains<D>::W);
        }
        continue;
      }
      const Real dist = math::sqrt(dist2);
      const Real delta = reach - dist;
      const bool i_first = idi < G.nbr_id(i, s);
      // canonical order: a is the lower id; n points from a to b
      const Vec3 n_ij = (Real(1) / dist) * d;
      const Vec3 n = i_first ? n_ij : (Real(-1)) * n_ij;
      const PairBody bj{load3<D>(G.v, j), load_spin<D>(G.w, j)};
      const Real mj = G.m(j);
      const Real ra = i_first ? ri : rj, rb = i_first ? rj : ri;
      const Real ma = i_first ? mi : mj, mb = i_first ? mj : mi;
      const Real Ij = G.inertia(j) + mj * rj * rj;
      const Real Ia = i_first ? Ii : Ij, Ib = i_first ? Ij : Ii;
      const int matj = G.mat(j);
      const ContactLaw law = p.laws(i_first ? mati * p.materials + matj : matj * p.materials + mati);
      const Real R = ra * rb / (ra + rb);
      const Real m = ma * mb / (ma + mb);
      const Real Ir = Ia * Ib / (Ia + Ib);
      const PairForces c = contact_pair(law, n, delta, ra - Real(0.5) * delta, rb - Real(0.5) * delta,
                                        R, m, Ir, i_first ? bi : bj, i_first ? bj : bi, xi_h, Mr_h, dt);
      store3<D>(G.hist_t, i, xi_h, s * D);
      store_spin<D>(G.hist_r, i, Mr_h, s * Grains<D>::W);
      if (i_first) {
        F += c.F_a;
        T += c.T_a;
      } else {
        F -= c.F_a;
        T += c.T_b;
      }
    }
    for (int k = 0; k < p.n_walls; ++k) {
      const WallPlane& w = p.walls(k);
      const Vec3 nw = vec3(w.n[0], w.n[1], w.n[2]);
      const Real gap = dot(xi - p.wall_point(w), nw);
      Vec3 xi_h = load3<D>(G.wall_t, i, k * D);
      Vec3 Mr_h = load_spin<D>(G.wall_r, i, k * Grains<D>::W);
      if (gap >= ri) {
        if (dot(xi_h, xi_h) + dot(Mr_h, Mr_h) > Real(0)) {
          store3<D>(G.wall_t, i, Vec3::zero(), k * D);
          store_spin<D>(G.wall_r, i, Vec3::zero(), k * Grains<D>::W);
        }
        continue;
      }
      const Real delta = ri - gap;
      const PairBody bw{vec3(w.u[0], w.u[1], w.u[2]), Vec3::zero()};
      const ContactLaw law = p.wall_laws(k * p.materials + mati);
      const PairForces c = contact_pair(law, (Real(-1)) * nw, delta, ri - delta, Real(0), ri, mi, Ii,
                                        bi, bw, xi_h, Mr_h, dt);
      store3<D>(G.wall_t, i, xi_h, k * D);
      store_spin<D>(G.wall_r, i, Mr_h, k * Grains<D>::W);
      F += c.F_a;
      T += c.T_a;
    }
    if (p.local_damping > Real(0)) {  // Cundall: each component opposes its velocity
      for (int a = 0; a < 3; ++a) {
        F[a] -= p.local_damping * math::fabs(F[a]) * (bi.v[a] > 0 ? Real(1) : bi.v[a] < 0 ? Real(-1) : Real(0));
        T[a] -= p.local_damping * math::fabs(T[a]) * (bi.w[a] > 0 ? Real(1) : bi.w[a] < 0 ? Real(-1) : Real(0));
      }
    }
    store3<D>(G.f, i, F);
    store_spin<D>(G.tq, i, T);
  }
};

}  // namespace

template <int D>
void grain_forces(const Grains<D>& G, const DemParams& p, double dt) {
  if (G.n == 0) return;
  Kokkos::parallel_for("geosph::dem::grain_forces", Kokkos::RangePolicy<>(0, G.n),
                       GrainForceGather<D>{G, p, Real(dt)});
}

template void grain_forces<2>(const Grains<2>&, const DemParams&, double);
template void grain_forces<3>(const Grains<3>&, const DemParams&, double);

}  // namespace geosph
