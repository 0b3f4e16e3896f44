// app/main: the `tumble` command line. Parses arguments with CLI11 and hands
// each subcommand to its own file in app/. Errors meant for the user arrive
// as tumble::InputError / RunAborted and end the program with a message and
// a non-zero exit code.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <csignal>
#include <cstdlib>
#include <iostream>

#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "app/openmp_wait.hpp"
#include "core/backend.hpp"
#include "core/error.hpp"
#include "core/precision.hpp"
#include "io/provenance.hpp"
#include "tumble/build_config.hpp"
#include "tumble/git_revision.hpp"

int main(int argc, char** argv) {
  tumble::app::bound_openmp_spinning(argv);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, reported
  // as an OutputError like a full disk, instead of SIGXFSZ killing the run.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::string version = std::string("tumble ") + TUMBLE_VERSION + " (git " + TUMBLE_GIT_REVISION + "), Kokkos " +
                              std::to_string(KOKKOS_VERSION / 10000) + "." + std::to_string((KOKKOS_VERSION / 100) % 100) +
                              "." + std::to_string(KOKKOS_VERSION % 100) + ", " + tumble::precision_name +
                              " precision";
  tumble::io::set_provenance({version, tumble::io::shell_quoted(argc, argv)});
  CLI::App app{"tumble: DEM simulation of granular mixing in tumbling blenders"};
  app.set_version_flag("--version", version);
  app.require_subcommand(1);
  // --backend and --threads may also come after the subcommand (tumble run CASE --threads 2):
  // the subcommands, which inherit this, pass options they do not know to the main command.
  app.fallthrough();
  tumble::app::CommonOptions common;
  common.backend = tumble::default_backend();
  app.add_option("--backend", common.backend, "Kokkos backend: cuda, openmp or serial (must be enabled in this build)");
  app.add_option("--threads", common.threads, "host threads for the OpenMP backend (default: all cores)")->check(tumble::app::thread_count());
  app.add_flag("--quiet", common.quiet, "no progress lines or notes on stderr (results, warnings and errors are still printed)");

  auto* info = app.add_subcommand("info", "version, Kokkos configuration, backends, devices, threads");
  tumble::app::register_commands(app, common);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too (exit 0, CLI11 prints them).
    if (e.get_exit_code() != 0) {
      const std::string problem = tumble::app::subcommand_problem(app, argc, argv);
      if (!problem.empty() && app.get_subcommands().empty()) {
        std::cerr << "tumble: error: " << problem << "\n";
        return 2;
      }
    }
    return app.exit(e);
  }
  try {
    tumble::app::KokkosSession session(common);
    if (info->parsed()) return tumble::app::run_info(common);
    return tumble::app::dispatch(app, common);
  } catch (const tumble::InputError& e) {
    std::cerr << "tumble: error: " << e.what() << "\n";
    return 2;
  } catch (const tumble::RunAborted& e) {
    std::cerr << "tumble: run stopped: " << e.what() << "\n";
    return 3;
  } catch (const tumble::OutputError& e) {
    std::cerr << "tumble: " << e.what()
              << "\n  (every file is replaced only when complete: those written before are intact; free space and "
                 "continue a blender run with --resume)\n";
    // A file whose last write failed can stay open inside HDF5, and HDF5's
    // own exit handler then crashes closing it: leave without exit
    // handlers (Kokkos is already finalised; every output is closed or
    // abandoned as a temporary).
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(4);
  } catch (const std::exception& e) {
    std::cerr << "tumble: internal error: " << e.what() << "\n";
    return 1;
  }
}
