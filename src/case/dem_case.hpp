// Parsing the grain (DEM) tables of a case (case/dem_case.cpp), called by case/case.cpp.
#pragma once
#include <string>

#include "case/case.hpp"
#include "case/section.hpp"

namespace geosph {

void read_grain_material(Section& m, Case& c, const std::string& name);  // model = "grain"
void read_grain_region(Section& r, Case& c, const std::string& name);    // kind = "grains"
void read_grain_wall(Section& r, Case& c, const std::string& name);      // type = "plane"
void read_grain_box(Section& r, Case& c, const std::string& name);       // type = "box_walls"
// [contacts.*] and [dem], once materials and geometry are read; checks the combination.
void read_dem(Section& root, Case& c);
// Probe types of grains; false when `type` is not one of them.
bool read_grain_probe(Section& p, const std::string& type, const Case& c, ProbeSpec& s);

}  // namespace geosph
