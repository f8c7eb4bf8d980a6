// Arithmetic on case values: "2*a", "a + dp/2", "sqrt(a / 9.81)". Numbers, named variables,
// + - * / ^, unary minus, parentheses, pi and sqrt, sin, cos, tan, abs (radians). Lets geometry
// follow a few named sizes (geometry.a, geometry.width) and dp, so `--set geometry.a=...` or `--set
// dp=...` rescales a whole case.
#pragma once
#include <map>
#include <string>

namespace geosph {

// Throws InputError naming the expression and the problem.
double evaluate_expression(const std::string& text, const std::map<std::string, double>& vars);

}  // namespace geosph
