// io/provenance: see the header.
#include "io/provenance.hpp"

#include <utility>

namespace tumble::io {
namespace {
Provenance& current() {
  static Provenance p;
  return p;
}
}  // namespace

void set_provenance(Provenance p) { current() = std::move(p); }
const Provenance& provenance() { return current(); }

std::string shell_quoted(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789-_./=:,+@%") == std::string::npos;
    if (i > 0) line += ' ';
    if (plain) {
      line += a;
      continue;
    }
    line += '\'';
    for (char ch : a) line += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    line += '\'';
  }
  return line;
}

}  // namespace tumble::io
