#include "soil/soil_rates.hpp"

#include <type_traits>

#include "soil/artificial_stress.hpp"
#include "soil/jaumann_stress_rate.hpp"
#include "soil/stress_force.hpp"
#include "soil/velocity_gradient.hpp"
#include "soil/wall_contact.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/continuity.hpp"

namespace geosph {

template <int D>
struct ArtificialStress {
  TensorView sigma, R;
  ScalarView rho;
  IntView mat;
  SoilTable soils;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Real eps = soils(mat(i)).as_epsilon;
    const SymTensor r = eps > Real(0) ? artificial_stress<D>(load_tensor(sigma, i), rho(i), eps)
                                      : SymTensor::zero();
    store_tensor(R, i, r);
  }
};

template <int D>
void compute_artificial_stress(const Particles<D>& P, const SoilTable& soils) {
  if (P.soil_end() <= P.soil_begin()) return;
  Kokkos::parallel_for("geosph::soil::artificial_stress",
                       Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
                       ArtificialStress<D>{P.sigma, P.R, P.rho, P.mat, soils});
}

// The soil gather. Scalar: one loop over the neighbours, each law taking its branch (fluid skipped,
// walls, the artificial stress only where a pair is in tension). SimdRows (2D with Verlet rows, on
// CPUs one SIMD loop over the row's pairs, compacted first where AVX-512 is there): the soil
// neighbours' terms but the artificial stress for every lane, masked and branch-free; then, for a
// particle that has wall neighbours or a neighbour that may be in tension, a scalar pass over the
// same neighbours adds the walls' terms and the artificial stress. 3D keeps the scalar loop: its SIMD lanes would sum 26 terms.
template <int D, KernelType K>
struct SoilRates {
  Particles<D> P;
  CellGrid<D> grid;
  SoilTable soils;
  WallTable walls;
  SphParams<D> prm;

  static constexpr bool SimdRows = D == 2;
  static constexpr int N = 12;  // the SIMD rows' sums: drho, acc (2), G (4), M (3), soil, extra

  // Whether the components a pair's force reads (the in-plane ones in 2D) are not all zero.
  template <int Dim>
  KOKKOS_FORCEINLINE_FUNCTION static bool nonzero(const SymTensor& t) {
    const bool in_plane = (t.xx != Real(0)) | (t.yy != Real(0)) | (t.xy != Real(0));
    if constexpr (Dim == 2) return in_plane;
    return in_plane | (t.zz != Real(0)) | (t.xz != Real(0)) | (t.yz != Real(0));
  }

  // The particle's own state, read once.
  struct Self {
    Vec<D> x, v;
    Real rho, inv_rho;
    SoilMaterial s;
    SymTensor sig, R;
    bool tension;
    SphParams<D> visc;  // Monaghan coefficients of this soil
  };

  // What the walls add, apart from the density rate and the velocity gradient.
  struct WallSums {
    Vec<D> acc, grad;  // their force, and sum V_j grad W (against the walls' normal)
    Real W = -1;       // the nearest wall's kernel value, its material and index
    int mat = -1, near = -1;
  };

  // Soil neighbour j's terms but the artificial stress: the density rate, the stress force, the
  // viscous force (Select: branch-free) and the velocity gradient's (VelocityGradientSum).
  KOKKOS_FORCEINLINE_FUNCTION Real soil_density_rate(int j, const Vec<D>& v_ij, const Vec<D>& gradW) const {
    return continuity_term(P.m(j), v_ij, gradW);
  }
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> soil_stress(const Self& s, int j, const SymTensor& sig_j, const Vec<D>& gradW) const {
    // m_j (sigma_i + sigma_j) / (rho_i rho_j) = V_j (sigma_i + sigma_j) / rho_i, walls included
    return stress_acceleration<D>(P.vol(j) * s.inv_rho, s.sig + sig_j, gradW);
  }
  template <bool Select>
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> soil_viscous(const Self& s, int j, const Vec<D>& v_ij, const Vec<D>& r_ij, Real r,
                                                  const Vec<D>& gradW) const {
    return viscous_acceleration<D, Select>(s.visc, P.m(j), s.s.c_p, Real(0.5) * (s.rho + P.rho(j)), v_ij, r_ij, r, gradW);
  }
  // The artificial stress between soil particles i and j, added to f where one is in tension.
  KOKKOS_FORCEINLINE_FUNCTION void add_tension(const Self& s, int j, Real r, const Vec<D>& gradW, Vec<D>& f) const {
    const SymTensor R_j = load_tensor(P.R, j);
    if (s.tension || nonzero<D>(R_j))
      f += artificial_stress_acceleration<D>(P.m(j), s.R + R_j, prm.kernel.template W_as<K>(r) / prm.W_dp, s.s.as_n,
                                             gradW);
  }

  // Wall neighbour j: its density rate and velocity gradient terms, its force and the nearest wall.
  KOKKOS_FORCEINLINE_FUNCTION void wall_pair(const Self& s, int j, const Vec<D>& r_ij, Real r, const Vec<D>& gradW,
                                             Real& drho, VelocityGradientSum<D>& vg, WallSums& w) const {
    // walls' velocity in the slip law (the water's extrapolation is another field in a coupled case)
    const VectorView<D>& wall_v = P.coupling_fields ? P.vg_soil : P.vg;
    const Real V_j = P.vol(j);
    const Vec<D> v_ij = s.v - load<D>(P.v, j);
    // walls have no soil density: they mirror the soil particle's (their mass V_j rho_i)
    const Real m_eff = V_j * s.rho;
    drho += continuity_term(m_eff, v_ij, gradW);  // the wall's own velocity
    const Vec<D> vv_ij = s.v - load<D>(wall_v, j);  // the slip law's
    vg.add(V_j, -vv_ij, r_ij, gradW);
    Vec<D> f = stress_acceleration<D>(V_j * s.inv_rho, s.sig + load_tensor(P.sigma, j), gradW);
    f += viscous_acceleration(s.visc, m_eff, s.s.c_p, s.rho, vv_ij, r_ij, r, gradW);
    f += wall_contact_acceleration<D>(prm.dp, s.s.c_p, r_ij, r, v_ij);
    w.acc += f;
    w.grad += V_j * gradW;
    const Real W = prm.kernel.template W_as<K>(r);
    if (W > w.W) {
      w.W = W;
      w.mat = P.mat(j);
      w.near = j;
    }
  }

  // A SIMD row's lane: soil neighbour j's terms (zero for any other entry, branch-free), and
  // whether the scalar pass must see j (a wall, or soil whose stress may be in tension: the
  // bound artificial_stress tests).
  KOKKOS_FORCEINLINE_FUNCTION void lane(const Self& s, int j, const Vec<D>& r_ij, Real r, bool keep, Real (&c)[N]) const {
    static_assert(D == 2, "the SIMD rows' soil law is 2D");
    const int kind_j = P.kind(j);
    const bool soil = kind_j == int(Kind::Soil), wall = kind_j == int(Kind::Wall);
    const Real dW = prm.kernel.template dWdr_over_r_as<K>(r);
    const Real F = (keep & soil) ? dW : Real(0);
    const Vec<D> gradW = F * r_ij;
    const Vec<D> v_ij = s.v - load<D>(P.v, j);
    const SymTensor sig_j = load_tensor(P.sigma, j);  // (the out-of-plane loads are dead: not gathered)
    c[0] = soil_density_rate(j, v_ij, gradW);
    const Vec<D> f = soil_stress(s, j, sig_j, gradW) + soil_viscous<true>(s, j, v_ij, r_ij, r, gradW);
    c[1] = f[0];
    c[2] = f[1];
    const auto t = VelocityGradientSum<D>::terms_2d(P.vol(j), -v_ij, r_ij, gradW);
    GEOSPH_UNROLL
    for (int k = 0; k < 7; ++k) c[3 + k] = t.t[k];
    c[10] = Real(keep & soil);
    const Real ax = math::fabs(sig_j.xy);
    const bool maybe_tension = math::max(sig_j.xx + ax, sig_j.yy + ax) > Real(0);
    c[11] = Real(keep & (wall | (soil & maybe_tension)));
  }

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    Self s;
    s.x = load<D>(P.x, i);
    s.v = load<D>(P.v, i);
    s.rho = P.rho(i);
    s.inv_rho = Real(1) / s.rho;
    s.s = soils(P.mat(i));
    s.sig = load_tensor(P.sigma, i);
    s.R = load_tensor(P.R, i);
    s.tension = nonzero<D>(s.R);
    s.visc = prm;
    s.visc.alpha = s.s.alpha;
    s.visc.beta = s.s.beta;
    Real drho = 0;
    Vec<D> acc = Vec<D>::zero();
    WallSums w;
    w.acc = w.grad = Vec<D>::zero();
    int soil_neighbours = 0;
    VelocityGradientSum<D> vg = VelocityGradientSum<D>::zero();
    const KernelGradientFactor<D, K> dWdr_over_r{prm.kernel};
    // The scalar loop: every term (All), or after the SIMD rows the walls' and the artificial stress.
    auto scalar_pass = [&](auto all) GEOSPH_INLINE_LAMBDA {
      grid.for_each_neighbour_with(s.x, i, dWdr_over_r, [&](int j, const Vec<D>& r_ij, Real r, Real dW) GEOSPH_INLINE_LAMBDA {
        const int kind_j = P.kind(j);
        if (kind_j == int(Kind::Fluid)) return;
        const Vec<D> gradW = dW * r_ij;
        if (kind_j == int(Kind::Wall)) {
          wall_pair(s, j, r_ij, r, gradW, drho, vg, w);
          return;
        }
        if constexpr (!decltype(all)::value) {
          add_tension(s, j, r, gradW, acc);
        } else {
          const Vec<D> v_ij = s.v - load<D>(P.v, j);
          drho += soil_density_rate(j, v_ij, gradW);
          vg.add(P.vol(j), -v_ij, r_ij, gradW);
          Vec<D> f = soil_stress(s, j, load_tensor(P.sigma, j), gradW);
          add_tension(s, j, r, gradW, f);
          f += soil_viscous<false>(s, j, v_ij, r_ij, r, gradW);
          acc += f;
          ++soil_neighbours;
        }
      });
    };
    bool scalar = true;
    if constexpr (SimdRows) {
      if (grid.has_row(i)) {
        scalar = false;
        Real sum[N] = {};
        auto masked = [&](int j, const Vec<D>& r_ij, Real r, bool keep, Real (&c)[N]) GEOSPH_INLINE_LAMBDA {
          lane(s, j, r_ij, r, keep, c);
        };
        grid.template sum_row_compact<N, false>(s.x, i, masked, sum);
        drho = sum[0];
        acc[0] = sum[1];
        acc[1] = sum[2];
        vg.add_terms_2d(sum + 3);
        soil_neighbours = int(sum[10]);
        if (sum[11] > Real(0) || s.tension) scalar_pass(std::false_type{});  // walls, or the artificial stress
      }
    }
    if (scalar) scalar_pass(std::true_type{});
    acc += prm.gravity;
    if (prm.damping > Real(0)) acc -= prm.damping * s.v;
    int friction_wall = -1;
    if (w.mat >= 0) {
      const WallMaterial wm = walls(w.mat);
      if (wm.slip == WallSlip::NoSlip) {
        acc += w.acc;
      } else {
        // Free-slip and friction keep the normal part of the walls' force, along n (from the walls
        // into the soil: -sum V_j grad W over wall neighbours); no-slip keeps all of it (its shear
        // comes from the soil stress the wall mirrors). Keeping all of it for free-slip, with the
        // slip law only in the wall velocity, went unstable in the at-rest column; dropping the
        // tangential part also drops the wall's share of the normal-stress gradient along the
        // wall, the likely cause of the at-rest column's few-% excess of sigma_v (docs/validation/soil.md). Friction
        // is added by the second pass (SoilWallFriction) from the load smoothed over the soil.
        const Real g2 = dot(w.grad, w.grad);
        const Vec<D> n = g2 > Real(0) ? (Real(-1) / math::sqrt(g2)) * w.grad : Vec<D>::zero();
        const Real fn = dot(w.acc, n);
        acc += fn * n;
        if (wm.slip == WallSlip::Friction && g2 > Real(0)) {
          friction_wall = w.near;
          P.wall_fn(i) = fn;
          store<D>(P.wall_n, i, n);
        }
      }
    }
    P.wall_near(i) = friction_wall;
    if (friction_wall < 0) P.friction_load(i) = Real(-1);
    const VelocityGradient L = vg.gradient(prm.gradient_correction);
    const Real lam = plastic_multiplier(s.sig, L.strain_rate(), s.s.el, s.s.yield);
    SymTensor rate = jaumann_stress_rate(s.sig, L, s.s.el, s.s.yield, lam);
    // A soil particle with no soil neighbour is a loose grain, not continuum: it carries no
    // stress. The rate takes its start-of-step stress to zero over the step. Without this, a
    // particle thrown off the toe kept the stress it had when contact broke (up to 100x the
    // column's), the wall extrapolated it, and it hovered and bounced over the floor forever.
    if (soil_neighbours == 0 && prm.dt > Real(0)) rate = (Real(-1) / prm.dt) * load_tensor(P.sigma0, i);
    P.drho(i) = drho;
    store<D>(P.a, i, acc);
    store_tensor(P.dsigma, i, rate);
    // equivalent plastic strain rate sqrt(2/3 e_p : e_p) = lambda' / sqrt(3) (deviatoric flow)
    P.deps_p(i) = lam * Real(0.5773502691896258);
  }
};

// Coulomb friction at soil walls, a pass after SoilRates and every other force on the soil (the
// coupling's drag and buoyancy included: it caps the sum). The friction on particle i is the
// tangential acceleration that would stop the soil's sliding against the wall over this step (the
// other forces on i, and the sliding velocity at the start of the step relative to the wall),
// capped at mu times the walls' normal load. Load and sliding velocity are Shepard means over the
// soil particles near i that touch a friction wall, not i's own: the base row's stress carries
// a period-3 pattern (about twice its mean), and capping each particle at its own max(f.n, 0)
// rectified it -- the caps summed to 2.25 times a block's normal load and held a block that
// should slide. And the load is not taken instantly: it relaxes towards the wall load over a slip
// of 2 dp. With the instant load, friction proportional to the local load fed back through the
// base layer's Poisson coupling (more friction -> the base compressed along the wall -> more
// normal stress there): an elastic block of nu >= 0.2 rocked and lagged Coulomb sliding by ~50 %
// in 0.3 s, while one of nu = 0.01-0.1, or with a uniform friction, slid right. Steady sliding
// with constant friction on an elastic body can be unstable in the continuum too (Adams 1995;
// Ranjith & Rice 2001), and a slip-length relaxation of the normal stress the strength sees is
// the usual regularisation (Prakash & Clifton 1993; Cochard & Rice 2000).
// docs/validation/friction_floor.md.
struct FrictionRelaxation {
  static constexpr Real slip_length = Real(2);    // in dp: the load relaxes over this much slip
  static constexpr Real creep_speed = Real(0.01);  // m/s: so the load also relaxes without sliding
};

template <int D>
struct SoilWallFriction {
  Particles<D> P;
  CellGrid<D> grid;
  WallTable walls;
  SphParams<D> prm;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int w = P.wall_near(i);
    if (w < 0) return;
    const Vec<D> x_i = load<D>(P.x, i);
    const Real W0 = prm.kernel.W(Real(0));
    Real sumW = W0 * P.m(i) / P.rho(i), sumFW = sumW * P.wall_fn(i);
    Vec<D> sumVr = sumW * (load<D>(P.v0, i) - load<D>(P.v, w));
    grid.for_each_neighbour(x_i, i, [&](int j, const Vec<D>&, Real r) GEOSPH_INLINE_LAMBDA {
      if (P.kind(j) != int(Kind::Soil) || P.wall_near(j) < 0) return;
      const Real VW = P.m(j) / P.rho(j) * prm.kernel.W(r);
      sumW += VW;
      sumFW += VW * P.wall_fn(j);
      sumVr += VW * (load<D>(P.v0, j) - load<D>(P.v, P.wall_near(j)));
    });
    const Real target = math::max(sumFW / sumW, Real(0));
    const Vec<D> n = load<D>(P.wall_n, i);
    Vec<D> vs = (Real(1) / sumW) * sumVr;  // sliding velocity along the wall
    vs -= dot(vs, n) * n;
    // The load the friction uses follows the wall load over a slip of FrictionRelaxation's length
    // (Prakash-Clifton's regularisation, as in Cochard & Rice 2000): a particle that just reached
    // the wall takes the load at once; a start-up evaluation (dt = 0) keeps the state (restarts).
    Real fn = P.friction_load(i);
    if (fn < Real(0)) {
      fn = target;
    } else if (prm.dt > Real(0)) {
      const Real speed = math::sqrt(dot(vs, vs));
      const Real rate = (speed + FrictionRelaxation::creep_speed) / (FrictionRelaxation::slip_length * prm.dp);
      fn += math::min(Real(1), prm.dt * rate) * (target - fn);
    }
    P.friction_load(i) = fn;
    const Vec<D> a_i = load<D>(P.a, i);
    Vec<D> u = a_i - dot(a_i, n) * n;  // tangential demand: the other forces ...
    if (prm.dt > Real(0)) u += (Real(1) / prm.dt) * vs;  // ... and the sliding, stopped over the step
    const Real um = math::sqrt(dot(u, u)), limit = walls(P.mat(w)).friction * fn;
    store<D>(P.a, i, a_i - (um > limit ? limit / um : Real(1)) * u);
  }
};

template <int D>
void compute_soil_rates(const Particles<D>& P, const CellGrid<D>& grid, const SoilTable& soils,
                        const WallTable& walls, const SphParams<D>& prm) {
  if (P.soil_end() <= P.soil_begin()) return;
  // Each neighbour's volume once a particle, not once a pair (the same operation: bit-identical).
  auto m = P.m, rho = P.rho, vol = P.vol;
  Kokkos::parallel_for("geosph::soil::volumes", Kokkos::RangePolicy<>(0, P.soil_end()),
                       KOKKOS_LAMBDA(int i) { vol(i) = m(i) / rho(i); });
  with_kernel_type(prm.kernel.type, [&](auto kernel) {
    Kokkos::parallel_for("geosph::soil::rates",
                         Kokkos::RangePolicy<Kokkos::Schedule<Kokkos::Dynamic>>(P.soil_begin(), P.soil_end()),
                         SoilRates<D, decltype(kernel)::value>{P, grid, soils, walls, prm});
  });
}

template <int D>
void apply_soil_wall_friction(const Particles<D>& P, const CellGrid<D>& grid, const WallTable& walls,
                              const SphParams<D>& prm) {
  if (P.soil_end() <= P.soil_begin() || !prm.friction_walls) return;  // no friction wall: nothing to cap
  Kokkos::parallel_for("geosph::soil::wall_friction", Kokkos::RangePolicy<>(P.soil_begin(), P.soil_end()),
                       SoilWallFriction<D>{P, grid, walls, prm});
}

template void compute_artificial_stress<2>(const Particles<2>&, const SoilTable&);
template void compute_artificial_stress<3>(const Particles<3>&, const SoilTable&);
template void compute_soil_rates<2>(const Particles<2>&, const CellGrid<2>&, const SoilTable&,
                                    const WallTable&, const SphParams<2>&);
template void compute_soil_rates<3>(const Particles<3>&, const CellGrid<3>&, const SoilTable&,
                                    const WallTable&, const SphParams<3>&);
template void apply_soil_wall_friction<2>(const Particles<2>&, const CellGrid<2>&, const WallTable&,
                                          const SphParams<2>&);
template void apply_soil_wall_friction<3>(const Particles<3>&, const CellGrid<3>&, const WallTable&,
                                          const SphParams<3>&);

}  // namespace geosph
