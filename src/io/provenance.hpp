// io/provenance: what made a file. The program sets it once at start
// (app/main: version, git revision, Kokkos version, command line); every
// HDF5 file io writes then carries it as the string attributes
// "tumble_version" and "command_line", so a snapshot or checkpoint found
// later says which build and command wrote it. Host only.
#pragma once
#include <string>

namespace tumble::io {

struct Provenance {
  std::string version;       // e.g. "tumble 0.1.0 (git 1a2b3c4d5e6f), Kokkos 3.4.1"
  std::string command_line;  // the arguments, shell-quoted
};

void set_provenance(Provenance p);
// Empty strings until set (tests, tools that never call set_provenance).
const Provenance& provenance();

// argv as one line a shell would read back (arguments with spaces or quotes
// in single quotes).
std::string shell_quoted(int argc, const char* const* argv);

}  // namespace tumble::io
