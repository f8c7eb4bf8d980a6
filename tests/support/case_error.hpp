// The message load_case throws for a case file with overrides, or "" when it loads.
#pragma once
#include <string>
#include <vector>

#include "case/case.hpp"
#include "util/error.hpp"

namespace geosph {

inline std::string case_error(const std::string& path, const std::vector<std::string>& sets) {
  try {
    load_case(path, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace geosph
