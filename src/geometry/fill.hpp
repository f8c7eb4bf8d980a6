// Turns the case's regions into particles on a lattice of spacing dp (host side, once).
// Boxes and polygons are filled at min + (i + 1/2) dp; a tank puts `layers` of wall particles
// outside its interior box, so the wall surface is the interior boundary and the first fluid
// and wall particles sit dp/2 on either side of it. A tank has no walls across periodic axes.
// With [lattice] surface (2D) every region's columns shift vertically by at most dp/2 so the
// surface lies dp/2 above a row: walls, soil and water shift alike and stay on one lattice.
#pragma once
#include <vector>

#include "case/case.hpp"

namespace geosph {

struct HostParticles {
  std::vector<std::array<double, 3>> x;
  std::vector<int> kind;      // Kind: 0 wall, 1 soil, 2 fluid
  std::vector<int> material;  // index into the wall, soil or fluid table
  std::vector<int> region;    // index into Case::regions
  std::size_t size() const { return x.size(); }
};

// Walls first, then soil, then fluid (the storage order). `layers_default` is used where a tank
// asks for 0 layers. Throws InputError for a region that holds no particles.
HostParticles fill_regions(const Case& c, int layers_default);

}  // namespace geosph
