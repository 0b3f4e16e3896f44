// app/cli_checks: checks of command-line values with messages a user can
// act on ("--threads: 0 is not a positive number"), instead of CLI11's
// built-in ranges, which print their bounds as 309-digit numbers.
#pragma once
#include <CLI/CLI.hpp>

namespace tumble::app {

CLI::Validator positive_number();      // > 0
CLI::Validator non_negative_number();  // >= 0
// A thread count from 1 to the hardware threads of this machine (more
// cannot run: the OpenMP runtime fails deep inside Kokkos).
CLI::Validator thread_count();

// When parsing failed because the command line names no known subcommand:
// "unknown subcommand 'runn' (did you mean 'run'?); the subcommands: ..."
// or "no subcommand given; the subcommands: ..."; otherwise "" (the parse
// error is another one). Options that take a value (--backend, --threads)
// are skipped with their value.
std::string subcommand_problem(const CLI::App& app, int argc, const char* const* argv);

}  // namespace tumble::app
