// Compile-time precision of every particle field (GEOSPH_REAL=double|float in CMake).
#pragma once

namespace geosph {
#ifdef GEOSPH_REAL_FLOAT
using Real = float;
#else
using Real = double;
#endif
}  // namespace geosph
