// libFuzzer target: the case parser (config::read_case_text) on arbitrary
// bytes. Every input must end in a CaseConfig or a tumble::InputError (the
// one-line message naming file, line and key); anything else (another
// exception, a crash, a sanitizer report, a hang) is a finding.
// Built and run by scripts/run-fuzz with clang (-fsanitize=fuzzer,address,
// undefined), seeded with the shipped cases; inputs that once failed are
// kept in tests/fuzz/regressions/ and run first.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/case_file.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tumble::config::read_case_text(text, "fuzz.toml");
  } catch (const tumble::InputError&) {
    // the expected answer to bad input
  }
  return 0;
}
