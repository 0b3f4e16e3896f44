// app/dispatch: wires the subcommand files into the CLI11 app.
#include <vector>

#include "app/commands.hpp"

namespace tumble::app {
namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

void register_commands(CLI::App& app, CommonOptions&) {
  registry().push_back(register_run(app));
  registry().push_back(register_sweep(app));
  registry().push_back(register_analyze(app));
  registry().push_back(register_geometry(app));
  registry().push_back(register_calibrate(app));
  registry().push_back(register_bench(app));
  // A subcommand's --help lists only its own options; the global ones work
  // after it too (main.cpp: fallthrough), so each help names them.
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    sub->footer("\nGlobal options (before or after the subcommand):\n"
                "  --backend TEXT  Kokkos backend: cuda, openmp or serial (must be enabled in this build)\n"
                "  --threads INT   host threads for the OpenMP backend (default: all cores)\n"
                "  --quiet         no progress lines or notes on stderr");
}

int dispatch(CLI::App&, const CommonOptions& common) {
  for (auto& c : registry())
    if (c.cli->parsed()) return c.run(common);
  return 2;
}

}  // namespace tumble::app
