// What a gather keeps between calls: the records its SIMD lanes across particles read the
// neighbours from (neighbour/row_lanes.hpp; allocated when the particles outgrow them, rewritten
// at each call). lanes = false runs the gather the lanes replace, where they would run (tests
// compare the two).
#pragma once
#include <cstddef>
#include <string>

#include "core/particles.hpp"

namespace geosph {

struct GatherScratch {
  ScalarView records;
  bool lanes = true;

  // Room for n records of width values (capacity of them when it grows), zeroed when allocated: a
  // gather may leave the records of particles it never reads the fields of (masked out) unwritten,
  // and they must hold finite values.
  void reserve(std::size_t n, std::size_t capacity, int width, const char* name) {
    if (records.extent(0) < n * std::size_t(width))
      records = ScalarView(std::string(name), capacity * std::size_t(width));
  }
};

}  // namespace geosph
