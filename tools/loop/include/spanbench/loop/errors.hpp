// Errors of the closed loop. InputError is bad input (a missing file, a frame or view that does
// not exist, a run outside the map): the CLI exits 2 with its message. Anything else is exit 1.
#pragma once

#include <stdexcept>

namespace spanbench::loop {

class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace spanbench::loop
