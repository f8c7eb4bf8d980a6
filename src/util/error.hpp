// Host-side errors. InputError: the user's input is wrong (case file, key, value, file path);
// RunError: the simulation itself failed (non-finite state, particle lost). Both carry a message
// that names what is wrong; the CLI prints it and exits non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace geosph {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace geosph
