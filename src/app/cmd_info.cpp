// app/cmd_info: `tumble info` prints what this build can do, so a user can
// check a GPU workstation before starting a study.
#include <Kokkos_Core.hpp>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include "tumble/build_config.hpp"
#include "tumble/git_revision.hpp"
#include "app/commands.hpp"
#include "core/backend.hpp"
#include "core/precision.hpp"

namespace tumble::app {

KokkosSession::KokkosSession(const CommonOptions& options) {
  // Validates the name before any device is touched.
  check_backend_name(options.backend);
  // Without a binding the OpenMP threads may migrate between cores; the
  // user's own OMP_PROC_BIND / OMP_PLACES win.
  setenv("OMP_PROC_BIND", "spread", 0);
  setenv("OMP_PLACES", "threads", 0);
#if KOKKOS_VERSION >= 30700
  Kokkos::InitializationSettings settings;  // Kokkos 3.7 and 4.x
  if (options.threads > 0) settings.set_num_threads(options.threads);
  Kokkos::initialize(settings);
#else
  Kokkos::InitArguments args;  // Kokkos 3.4 - 3.6
  if (options.threads > 0) args.num_threads = options.threads;
  Kokkos::initialize(args);
#endif
}

KokkosSession::~KokkosSession() { Kokkos::finalize(); }

int run_info(const CommonOptions& common) {
  std::cout << "tumble " << TUMBLE_VERSION << " (git " << TUMBLE_GIT_REVISION << ")\n";
  std::cout << "Kokkos " << KOKKOS_VERSION / 10000 << "." << (KOKKOS_VERSION / 100) % 100 << "."
            << KOKKOS_VERSION % 100 << "\n";
  std::cout << "enabled backends:";
  for (auto name : enabled_backend_names) std::cout << " " << name;
  std::cout << "\nselected backend: " << common.backend << "\n";
  std::cout << "host hardware threads: " << std::thread::hardware_concurrency() << "\n";
#ifdef KOKKOS_ENABLE_OPENMP
  std::cout << "OpenMP backend threads: " << Kokkos::OpenMP::concurrency() << "\n";
#endif
  const bool law_in_float = sizeof(LawReal) < sizeof(double);
  std::cout << "precision: " << precision_name
            << (sizeof(StateReal) == sizeof(double) ? " (the whole particle state in double)\n"
                : law_in_float ? " (positions, velocities, spins and the pair geometry in double; the contact law "
                                 "in float; forces, torques, 1/I and contact histories stored in float)\n"
                               : " (positions, velocities, spins and contact arithmetic in double; forces, "
                                 "torques, 1/I and contact histories stored in float)\n");
  std::ostringstream config;
  Kokkos::print_configuration(config, true);
  std::cout << "--- Kokkos configuration ---\n" << config.str();
  return 0;
}

}  // namespace tumble::app
