// app/commands: the subcommands of `tumble`. Each lives in its own file
// (cmd_*.cpp), registers its options on the CLI11 app and runs when chosen.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace tumble::app {

struct CommonOptions {
  std::string backend;
  int threads = 0;  // 0: Kokkos' default (all cores)
  bool quiet = false;  // --quiet: no progress lines or notes on stderr; results and errors still printed
};

// Initialises Kokkos for the chosen backend and thread count, finalises on exit.
class KokkosSession {
 public:
  explicit KokkosSession(const CommonOptions& options);
  ~KokkosSession();
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;
};

struct Command {
  CLI::App* cli;
  std::function<int(const CommonOptions&)> run;
};

// One function per subcommand file; each adds its CLI11 subcommand.
Command register_run(CLI::App& app);
Command register_calibrate(CLI::App& app);
Command register_geometry(CLI::App& app);
Command register_sweep(CLI::App& app);
Command register_analyze(CLI::App& app);
Command register_bench(CLI::App& app);

void register_commands(CLI::App& app, CommonOptions& common);
int dispatch(CLI::App& app, const CommonOptions& common);
int run_info(const CommonOptions& common);

}  // namespace tumble::app
