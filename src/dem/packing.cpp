#include "dem/packing.hpp"

#include <cmath>
#include <random>
#include <unordered_map>

#include "util/error.hpp"

namespace geosph {

namespace {

void lattice(const Case& c, const GrainRegionSpec& g, std::vector<GrainSeed>& out) {
  const int D = c.dimension;
  long n[3] = {1, 1, 1};
  for (int a = 0; a < D; ++a) n[a] = long(std::floor((g.max[a] - g.min[a]) / c.dp + 1e-9));
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i) {
        GrainSeed s;
        const long idx[3] = {i, j, k};
        for (int a = 0; a < D; ++a) s.x[a] = g.min[a] + (idx[a] + 0.5) * c.dp;
        s.r = 0.5 * g.diameters[0];
        out.push_back(s);
      }
}

// Random sequential addition on a hash grid of cells one largest diameter wide.
void random_fill(const Case& c, const GrainRegionSpec& g, std::vector<GrainSeed>& out) {
  const int D = c.dimension;
  std::mt19937_64 rng(g.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double dmax = 0;
  for (double d : g.diameters) dmax = std::max(dmax, d);
  const double cell = dmax;
  auto key = [&](const double* x) {
    long long k = 0;
    for (int a = D - 1; a >= 0; --a)
      k = k * 1000003LL + (long long)std::floor((x[a] - g.min[a]) / cell);
    return k;
  };
  std::unordered_map<long long, std::vector<int>> grid;
  std::vector<GrainSeed> placed;
  const long attempts = 200 * g.count + 10000;
  for (long t = 0; t < attempts && long(placed.size()) < g.count; ++t) {
    GrainSeed s;
    if (g.uniform)
      s.r = 0.5 * (g.diameters[0] + U(rng) * (g.diameters[1] - g.diameters[0]));
    else
      s.r = 0.5 * g.diameters[std::min<std::size_t>(g.diameters.size() - 1,
                                                    std::size_t(U(rng) * g.diameters.size()))];
    bool fits = true;
    for (int a = 0; a < D; ++a) {
      const double span = g.max[a] - g.min[a] - 2 * s.r;
      if (span < 0) fits = false;
      s.x[a] = g.min[a] + s.r + U(rng) * std::max(span, 0.0);
    }
    if (!fits) continue;
    long ci[3] = {0, 0, 0};
    for (int a = 0; a < D; ++a) ci[a] = long(std::floor((s.x[a] - g.min[a]) / cell));
    for (int dz = (D == 3 ? -1 : 0); dz <= (D == 3 ? 1 : 0) && fits; ++dz)
      for (int dy = -1; dy <= 1 && fits; ++dy)
        for (int dx = -1; dx <= 1 && fits; ++dx) {
          const long o[3] = {dx, dy, dz};
          long long k = 0;
          for (int a = D - 1; a >= 0; --a) k = k * 1000003LL + (ci[a] + o[a]);
          auto it = grid.find(k);
          if (it == grid.end()) continue;
          for (int q : it->second) {
            double d2 = 0;
            for (int a = 0; a < D; ++a) d2 += (s.x[a] - placed[q].x[a]) * (s.x[a] - placed[q].x[a]);
            const double reach = s.r + placed[q].r;
            if (d2 < reach * reach) {
              fits = false;
              break;
            }
          }
        }
    if (!fits) continue;
    grid[key(s.x)].push_back(int(placed.size()));
    placed.push_back(s);
  }
  if (long(placed.size()) < g.count)
    throw InputError(c.file + ": [geometry." + g.name + "]: random insertion placed " +
                     std::to_string(placed.size()) + " of " + std::to_string(g.count) +
                     " grains: the box is too full for random sequential "
                     "addition (about 0.38 solid fraction in 3D, 0.55 in 2D); enlarge it and "
                     "compress with walls");
  out.insert(out.end(), placed.begin(), placed.end());
}

}  // namespace

std::vector<GrainSeed> pack_grains(const Case& c) {
  std::vector<GrainSeed> all;
  for (const auto& g : c.dem.regions) {
    const std::size_t first = all.size();
    if (g.lattice)
      lattice(c, g, all);
    else
      random_fill(c, g, all);
    if (all.size() == first)
      throw InputError(c.file + ": [geometry." + g.name +
                       "] holds no grain (box smaller than dp?)");
    for (std::size_t k = first; k < all.size(); ++k) {
      all[k].mat = g.material;
      for (int a = 0; a < c.dimension; ++a) all[k].v[a] = g.velocity[a];
      if (c.dimension == 3)
        for (int a = 0; a < 3; ++a) all[k].w[a] = g.spin[a];
      else
        all[k].w[2] = g.spin[0];
    }
  }
  return all;
}

}  // namespace geosph
