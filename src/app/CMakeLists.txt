# The `tumble` commands. Only main.cpp (Kokkos initialisation through
# cmd_info's KokkosSession), cmd_info.cpp and dispatch.cpp are Kokkos files;
# the runs work on the plain Engine interface (integration/engine.hpp) and
# are host-only code, compiled once whatever the backends.
target_sources(tumble_engine PRIVATE cmd_info.cpp dispatch.cpp)
set(app_host_sources cmd_run.cpp explicit_run.cpp blender_run.cpp blender_pictures.cpp event_schedule.cpp
    run_phase.cpp interrupt.cpp cmd_calibrate.cpp cmd_geometry.cpp cmd_sweep.cpp cmd_analyze.cpp cmd_bench.cpp blender_setup.cpp
    checkpoint_file.cpp run_directory.cpp progress.cpp cli_checks.cpp memory_check.cpp openmp_wait.cpp run_log.cpp
    sweep_workers.cpp sweep_slurm.cpp)
target_sources(tumble_engine PRIVATE ${app_host_sources})
tumble_host_only(${app_host_sources})
