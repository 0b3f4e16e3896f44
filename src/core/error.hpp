// core/error: the exception types user-facing errors travel in. The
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

// An output file could not be written (disk full, no permission, a folder
// gone). Every file tumble writes is replaced only when complete
// (io/atomic_file), so what was written before is intact.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tumble
