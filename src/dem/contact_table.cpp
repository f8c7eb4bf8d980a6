#include "dem/contact_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace geosph {

namespace {
const ContactSpec& spec_between(const Case& c, int p, int q) {
  static const ContactSpec none;
  const std::string &a = c.dem.materials[p].name, &b = c.dem.materials[q].name;
  const ContactSpec* fallback = nullptr;
  for (const auto& k : c.dem.contacts) {
    if (k.between.empty())
      fallback = &k;
    else if ((k.between[0] == a && k.between[1] == b) || (k.between[0] == b && k.between[1] == a))
      return k;
  }
  if (!fallback) return none;
  return *fallback;  // the parser made sure there is one (rigid pairs aside: they never meet)
}
double inv_E(const GrainMaterialSpec& m) { return m.rigid ? 0.0 : (1 - m.nu * m.nu) / m.E; }
double inv_G(const GrainMaterialSpec& m) {
  return m.rigid ? 0.0 : 2 * (2 - m.nu) * (1 + m.nu) / m.E;
}
}  // namespace

double restitution_of(double beta, bool hertz, bool clip) {
  // u'' = -u^p - c u^q u', u(0) = 0, u'(0) = 1 (overlap and time scaled by the impact's); the
  // contact ends when u returns to 0 or, clipped, when the force would pull.
  const double c = hertz ? std::sqrt(5.0) * beta : 2 * beta;
  auto acc = [&](double u, double w) {
    if (u <= 0) return 0.0;
    double f = (hertz ? std::pow(u, 1.5) : u) + c * (hertz ? std::pow(u, 0.25) : 1.0) * w;
    if (clip && f < 0) f = 0;
    return -f;
  };
  double u = 0, w = 1, t = 0;
  const double dt = 2e-4;
  for (int step = 0; step < 10000000; ++step) {
    const double k1u = w, k1w = acc(u, w);
    const double k2u = w + 0.5 * dt * k1w, k2w = acc(u + 0.5 * dt * k1u, w + 0.5 * dt * k1w);
    const double k3u = w + 0.5 * dt * k2w, k3w = acc(u + 0.5 * dt * k2u, w + 0.5 * dt * k2w);
    const double k4u = w + dt * k3w, k4w = acc(u + dt * k3u, w + dt * k3w);
    const double un = u + dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    const double wn = w + dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    t += dt;
    if (un <= 0) {  // back to first touch: interpolate the crossing
      const double s = u / (u - un);
      return -(w + s * (wn - w));
    }
    if (clip && wn < 0 && acc(un, wn) == 0) return -wn;  // force gone: separates at this speed
    u = un;
    w = wn;
  }
  return 0;
}

double damping_ratio(double e, bool hertz, bool clip) {
  if (e >= 1) return 0;
  const double l = std::log(e);
  const double beta = -l / std::sqrt(l * l + M_PI * M_PI);
  if (!clip) return beta;
  // each material pair asks again (final and preparation laws, grains and walls): remember
  static std::map<std::pair<double, bool>, double> known;
  const auto key = std::make_pair(e, hertz);
  const auto hit = known.find(key);
  if (hit != known.end()) return hit->second;
  double lo = beta, hi = beta;  // clipping returns more: more damping is needed
  while (restitution_of(hi, hertz, true) > e && hi < 1e3) hi *= 2;
  for (int it = 0; it < 40; ++it) {  // 1e-12 of the bracket
    const double mid = 0.5 * (lo + hi);
    (restitution_of(mid, hertz, true) > e ? lo : hi) = mid;
  }
  return known[key] = 0.5 * (lo + hi);
}

ContactLaw make_contact_law(const Case& c, int p, int q, bool preparation) {
  const ContactSpec& k = spec_between(c, p, q);
  const GrainMaterialSpec &a = c.dem.materials[p], &b = c.dem.materials[q];
  ContactLaw law;
  const bool hertz = k.normal == GrainNormal::Hertz;
  law.normal = hertz ? NormalModel::Hertz : NormalModel::Linear;
  law.tangential =
      k.tangential == GrainTangential::None ? TangentialModel::None : TangentialModel::Spring;
  law.rolling = k.rolling == GrainRolling::None             ? RollingModel::None
                : k.rolling == GrainRolling::ConstantTorque ? RollingModel::ConstantTorque
                                                            : RollingModel::Epsd;
  const double iE = inv_E(a) + inv_E(b), iG = inv_G(a) + inv_G(b);
  law.E_star = Real(iE > 0 ? 1 / iE : 0);
  law.G_star = Real(iG > 0 ? 1 / iG : 0);
  law.kn = Real(k.kn);
  const double ratio =
      hertz ? (iE > 0 ? 4 * (1 / iG) / (1 / iE) : 0) : k.kt_over_kn;  // Mindlin 8G*a over 2E*a
  law.kt_over_S = Real(ratio);
  law.sqrt_kt_over_S = Real(std::sqrt(ratio));
  law.beta_n = Real(damping_ratio(k.restitution, hertz, k.clip));
  law.beta_t = Real(damping_ratio(k.restitution, hertz, false));
  law.mu = Real(preparation && k.preparation_friction >= 0 ? k.preparation_friction : k.friction);
  law.mu_r = Real(k.rolling_friction);
  law.eta_r = Real(k.rolling_damping);
  law.clip = k.clip ? 1 : 0;
  return law;
}

double critical_time(const Case& c, double rmin) {
  double t = 1e300;
  for (std::size_t p = 0; p < c.dem.materials.size(); ++p) {
    const GrainMaterialSpec& m = c.dem.materials[p];
    if (m.rigid) continue;
    const ContactSpec& k = spec_between(c, int(p), int(p));
    if (k.normal == GrainNormal::Hertz) {
      const double G = m.E / (2 * (1 + m.nu));
      t = std::min(t, M_PI * rmin * std::sqrt(m.density / G) / (0.1631 * m.nu + 0.8766));
    } else {
      const double mass = m.density * (c.dimension == 3 ? 4.0 / 3.0 * M_PI * rmin * rmin * rmin
                                                        : M_PI * rmin * rmin);
      t = std::min(t, M_PI * std::sqrt(0.5 * mass / k.kn));
    }
  }
  return t;
}

}  // namespace geosph
