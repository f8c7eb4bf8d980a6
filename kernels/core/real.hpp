// Compile-time precision of every particle field (GEOSPH_REAL=double|float in CMake).
#pragma once

namespace geosph {
#ifdef GEOSPH_REAL_FLOAT
using Real = float;
#else
using Real = double;
#endif
// Machine epsilon of Real, usable in device code without relaxed constexpr.
constexpr Real real_epsilon = sizeof(Real) == 8 ? Real(2.220446049250313e-16) : Real(1.1920929e-7);
}  // namespace geosph
