// core/error: the one exception type user-facing errors travel in. The
// message already names the file, the key and the line where known; main()
// prints it and exits non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace tumble {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that had to stop (lost particle, NaN, interrupted); carries what the
// user needs to resume or diagnose.
class RunAborted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tumble
