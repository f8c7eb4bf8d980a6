// snapshot_drift A.h5 B.h5 LENGTH SPEED [MAX_DX MAX_DV]: how far two runs of one case have
// drifted apart (a GPU run against a CPU one, float against double): the largest position
// difference over the soil, fluid and grain particles relative to LENGTH (the spacing dp) and the
// largest velocity difference relative to SPEED (e.g. sqrt(g H)), as one line of JSON; with the
// limits it exits 1 when either is past its limit. Particles are matched by index: run both with
// `--set sph.reorder_every=0` and a fixed step (`time.dt_max` below the CFL limit), so both keep
// the initial order and take the same steps (grains are never reordered).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "io/snapshot.hpp"
#include "util/error.hpp"

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7) {
    std::fprintf(stderr, "usage: snapshot_drift A.h5 B.h5 LENGTH SPEED [MAX_DX MAX_DV]\n");
    return 2;
  }
  try {
    const geosph::SnapshotData a = geosph::read_snapshot(argv[1]),
                               b = geosph::read_snapshot(argv[2]);
    const double length = std::atof(argv[3]), speed = std::atof(argv[4]);
    if (!(length > 0) || !(speed > 0)) throw geosph::InputError("LENGTH and SPEED must be > 0");
    if (a.size() != b.size() || a.dimension != b.dimension || a.kind() != b.kind() ||
        a.x().size() != b.x().size())
      throw geosph::InputError(std::string(argv[1]) + " and " + argv[2] +
                               " hold different particle sets");
    if (a.step != b.step)
      throw geosph::InputError("the snapshots are at steps " + std::to_string(a.step) + " and " +
                               std::to_string(b.step) + ": run both with the same fixed step");
    const std::size_t n = a.size(), cols = a.x().size() / std::max<std::size_t>(n, 1);
    double dx = 0, dv = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!a.kind().empty() && a.kind()[i] == 0) continue;  // walls: prescribed (grains: no kinds)
      double sx = 0, sv = 0;
      for (std::size_t k = 0; k < cols; ++k) {
        const double ex = double(a.x()[i * cols + k]) - double(b.x()[i * cols + k]);
        const double ev = double(a.v()[i * cols + k]) - double(b.v()[i * cols + k]);
        sx += ex * ex;
        sv += ev * ev;
      }
      dx = std::max(dx, std::sqrt(sx));
      dv = std::max(dv, std::sqrt(sv));
    }
    // with limits: exit 1 when either drift exceeds its limit (a GPU run that left the CPU's)
    const bool limited = argc == 7;
    const double max_dx = limited ? std::atof(argv[5]) : 0,
                 max_dv = limited ? std::atof(argv[6]) : 0;
    const bool within = !limited || (dx / length <= max_dx && dv / speed <= max_dv);
    std::printf(
        "{\"particles\": %zu, \"step\": %ld, \"time\": %.9g, \"max_dx_over_length\": %.3e, "
        "\"max_dv_over_speed\": %.3e%s}\n",
        n, a.step, a.time, dx / length, dv / speed,
        limited ? (within ? ", \"within_limits\": true" : ", \"within_limits\": false") : "");
    return within ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "snapshot_drift: %s\n", e.what());
    return 2;
  }
}
