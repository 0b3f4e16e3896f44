# Commands that drive the engine (cmd_run: templated on the backend) and the
# host-only set-up, analysis and file handling around them.
target_sources(tumble_engine PRIVATE cmd_info.cpp dispatch.cpp cmd_run.cpp)
set(app_host_sources cmd_calibrate.cpp cmd_geometry.cpp cmd_sweep.cpp cmd_analyze.cpp blender_setup.cpp
    checkpoint_file.cpp run_directory.cpp progress.cpp)
target_sources(tumble_engine PRIVATE ${app_host_sources})
tumble_host_only(${app_host_sources})
