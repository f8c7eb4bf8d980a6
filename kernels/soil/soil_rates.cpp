#include "soil/soil_rates.hpp"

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

template <int D, KernelType K>
struct SoilRates {
  Particles<D> P;
  CellGrid<D> grid;
  SoilTable soils;
  WallTable walls;
  SphParams<D> prm;

  // Whether the components a pair's force reads (the in-plane ones in 2D) are not all zero.
  template <int Dim>
  KOKKOS_FORCEINLINE_FUNCTION static bool nonzero(const SymTensor& t) {
    const bool in_plane = (t.xx != Real(0)) | (t.yy != Real(0)) | (t.xy != Real(0));
    if constexpr (Dim == 2) return in_plane;
    return in_plane | (t.zz != Real(0)) | (t.xz != Real(0)) | (t.yz != Real(0));
  }

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const Vec<D> x_i = load<D>(P.x, i);
    const Vec<D> v_i = load<D>(P.v, i);
    const Real rho_i = P.rho(i), inv_rho_i = Real(1) / rho_i;
    const SoilMaterial s_i = soils(P.mat(i));
    const SymTensor sig_i = load_tensor(P.sigma, i);
    const SymTensor R_i = load_tensor(P.R, i);
    const bool tension_i = nonzero<D>(R_i);
    SphParams<D> visc = prm;  // Monaghan coefficients of this soil
    visc.alpha = s_i.alpha;
    visc.beta = s_i.beta;
    Real drho = 0;
    Vec<D> acc = Vec<D>::zero(), acc_wall = Vec<D>::zero(), wall_grad = Vec<D>::zero();
    Real wall_W = -1;
    int wall_mat = -1, wall_near = -1, soil_neighbours = 0;
    VelocityGradientSum<D> vg = VelocityGradientSum<D>::zero();
    // walls' velocity in the slip law (the water's extrapolation is another field in a coupled case)
    const VectorView<D>& wall_v = P.coupling_fields ? P.vg_soil : P.vg;
    const auto dWdr_over_r = [&](Real r) GEOSPH_INLINE_LAMBDA { return prm.kernel.template dWdr_over_r_as<K>(r); };
    grid.for_each_neighbour_with(x_i, i, dWdr_over_r, [&](int j, const Vec<D>& r_ij, Real r, Real dW) GEOSPH_INLINE_LAMBDA {
      const int kind_j = P.kind(j);
      if (kind_j == int(Kind::Fluid)) return;
      const Vec<D> gradW = dW * r_ij;
      const Real m_j = P.m(j);
      const Real V_j = P.vol(j);
      const Vec<D> v_ij = v_i - load<D>(P.v, j);
      // m_j (sigma_i + sigma_j) / (rho_i rho_j) = V_j (sigma_i + sigma_j) / rho_i, walls included
      const Real k_sig = V_j * inv_rho_i;
      if (kind_j == int(Kind::Wall)) {
        // walls have no soil density: they mirror the soil particle's (their mass V_j rho_i)
        const Real m_eff = V_j * rho_i;
        drho += continuity_term(m_eff, v_ij, gradW);  // the wall's own velocity
        const Vec<D> vv_ij = v_i - load<D>(wall_v, j);  // the slip law's
        vg.add(V_j, -vv_ij, r_ij, gradW);
        Vec<D> f = stress_acceleration<D>(k_sig, sig_i + load_tensor(P.sigma, j), gradW);
        f += viscous_acceleration(visc, m_eff, s_i.c_p, rho_i, vv_ij, r_ij, r, gradW);
        f += wall_contact_acceleration<D>(prm.dp, s_i.c_p, r_ij, r, v_ij);
        acc_wall += f;
        wall_grad += V_j * gradW;
        const Real W = prm.kernel.template W_as<K>(r);
        if (W > wall_W) {
          wall_W = W;
          wall_mat = P.mat(j);
          wall_near = j;
        }
        return;
      }
      drho += continuity_term(m_j, v_ij, gradW);
      vg.add(V_j, -v_ij, r_ij, gradW);
      Vec<D> f = stress_acceleration<D>(k_sig, sig_i + load_tensor(P.sigma, j), gradW);
      const SymTensor R_j = load_tensor(P.R, j);
      if (tension_i || nonzero<D>(R_j))
        f += artificial_stress_acceleration<D>(m_j, R_i + R_j, prm.kernel.template W_as<K>(r) / prm.W_dp, s_i.as_n, gradW);
      f += viscous_acceleration(visc, m_j, s_i.c_p, Real(0.5) * (rho_i + P.rho(j)), v_ij, r_ij, r, gradW);
      acc += f;
      ++soil_neighbours;
    });
    acc += prm.gravity;
    if (prm.damping > Real(0)) acc -= prm.damping * v_i;
    int friction_wall = -1;
    if (wall_mat >= 0) {
      const WallMaterial wm = walls(wall_mat);
      if (wm.slip == WallSlip::NoSlip) {
        acc += acc_wall;
      } else {
        // Free-slip and friction keep the normal part of the walls' force, along n (from the walls
        // into the soil: -sum V_j grad W over wall neighbours); no-slip keeps all of it (its shear
        // comes from the soil stress the wall mirrors). Keeping all of it for free-slip, with the
        // slip law only in the wall velocity, went unstable in the at-rest column; dropping the
        // tangential part also drops the wall's share of the normal-stress gradient along the
        // wall, the likely cause of the at-rest column's few-% excess of sigma_v (docs/validation/soil.md). Friction
        // is added by the second pass (SoilWallFriction) from the load smoothed over the soil.
        const Real g2 = dot(wall_grad, wall_grad);
        const Vec<D> n = g2 > Real(0) ? (Real(-1) / math::sqrt(g2)) * wall_grad : Vec<D>::zero();
        const Real fn = dot(acc_wall, n);
        acc += fn * n;
        if (wm.slip == WallSlip::Friction && g2 > Real(0)) {
          friction_wall = wall_near;
          P.wall_fn(i) = fn;
          store<D>(P.wall_n, i, n);
        }
      }
    }
    P.wall_near(i) = friction_wall;
    if (friction_wall < 0) P.friction_load(i) = Real(-1);
    const VelocityGradient L = vg.gradient(prm.gradient_correction);
    const Real lam = plastic_multiplier(sig_i, L.strain_rate(), s_i.el, s_i.yield);
    SymTensor rate = jaumann_stress_rate(sig_i, L, s_i.el, s_i.yield, lam);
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
