// Totals over the grains for probes: energies, contact counts (from the current overlaps) and
// the forces of the unbalanced-force ratio. One reduction of an array of sums.
#include "dem/dem_kernels.hpp"
#include "dem/normal_force.hpp"
#include "dem/vec3.hpp"

namespace geosph {

namespace {
constexpr int n_totals = 8;

template <int D>
struct TotalsFunctor {
  using value_type = double[];
  unsigned value_count = n_totals;
  Grains<D> G;
  DemParams p;

  KOKKOS_INLINE_FUNCTION void init(double* s) const {
    for (int k = 0; k < n_totals; ++k) s[k] = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double* s, const volatile double* o) const {
    for (int k = 0; k < n_totals; ++k) s[k] += o[k];
  }
  KOKKOS_INLINE_FUNCTION void join(double* s, const double* o) const {
    for (int k = 0; k < n_totals; ++k) s[k] += o[k];
  }
  KOKKOS_INLINE_FUNCTION void operator()(int i, double* s) const {
    const Vec3 v = load3<D>(G.v, i), w = load_spin<D>(G.w, i), f = load3<D>(G.f, i);
    s[0] += 0.5 * G.m(i) * dot(v, v);
    s[1] += 0.5 * G.inertia(i) * dot(w, w);
    s[6] += math::sqrt(dot(f, f));
    const Vec3 xi = load3<D>(G.x, i);
    const Real ri = G.radius(i);
    int touching = 0;
    for (int k = 0; k < G.nn(i); ++k) {
      const int j = G.nbr(i, k);
      Vec3 d = load3<D>(G.x, j) - xi;
      p.minimum_image(d, D);
      const Real reach = ri + G.radius(j), dist = math::sqrt(dot(d, d));
      if (dist >= reach) continue;
      ++touching;
      if (G.id(i) < G.nbr_id(i, k)) {
        s[2] += 1;
        const ContactLaw law = p.laws(G.mat(i) * p.materials + G.mat(j));
        const Real R = ri * G.radius(j) / reach, m = G.m(i) * G.m(j) / (G.m(i) + G.m(j));
        ContactLaw elastic = law;
        elastic.beta_n = 0;
        s[7] += normal_force(elastic, reach - dist, Real(0), R, m).F;
      }
    }
    for (int k = 0; k < p.n_walls; ++k) {
      const WallPlane& wp = p.walls(k);
      const Real gap = dot(xi - p.wall_point(wp), vec3(wp.n[0], wp.n[1], wp.n[2]));
      if (gap >= ri) continue;
      ++touching;
      s[3] += 1;
      ContactLaw elastic = p.wall_laws(k * p.materials + G.mat(i));
      elastic.beta_n = 0;
      s[7] += normal_force(elastic, ri - gap, Real(0), ri, G.m(i)).F;
    }
    s[4] += touching == 0;
    s[5] += touching == 1;
  }
};
}  // namespace

template <int D>
GrainTotals grain_totals(const Grains<D>& G, const DemParams& p) {
  double s[n_totals] = {0, 0, 0, 0, 0, 0, 0, 0};
  if (G.n > 0)
    Kokkos::parallel_reduce("geosph::dem::grain_totals", Kokkos::RangePolicy<>(0, G.n),
                            TotalsFunctor<D>{n_totals, G, p}, s);
  GrainTotals t;
  t.kinetic = s[0];
  t.rotational = s[1];
  t.contacts = s[2];
  t.wall_contacts = s[3];
  t.no_contact = s[4];
  t.one_contact = s[5];
  t.net_force = s[6];
  t.contact_force = s[7];
  return t;
}

template GrainTotals grain_totals<2>(const Grains<2>&, const DemParams&);
template GrainTotals grain_totals<3>(const Grains<3>&, const DemParams&);

}  // namespace geosph
