# Device tests: nvcc compiles them in a CUDA build, so they include only
# plain headers, Kokkos and integration/simulation.hpp. The tote they use
# comes from host-only helpers in tests/support (grid_wall_test samples its
# grid; exact_containment_test judges containment with the exact solids).
target_sources(tumble_tests PRIVATE grid_wall_test.cpp grid_band_test.cpp exact_containment_test.cpp wall_candidates_test.cpp)
# Host-only (toml++, Eigen): the blender tests that start from a case file,
# run on every enabled backend through make_engine, and the support files
# that build the tote from the geometry library.
set(blender_host_sources
  rotating_blender_test.cpp
  symmetry_test.cpp
  mesh_body_fill_test.cpp
  drum_end_plates_test.cpp
  ../support/tote_world.cpp
  ../support/tote_grid.cpp)
target_sources(tumble_tests PRIVATE ${blender_host_sources})
tumble_host_only(${blender_host_sources})
