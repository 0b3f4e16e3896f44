target_sources(tumble_tests PRIVATE rotating_blender_test.cpp grid_wall_test.cpp symmetry_test.cpp)
# Containment judged with the exact solids; its helper builds the tote from
# the geometry library (host only: Eigen).
set(blender_support_sources ../support/tote_world.cpp)
target_sources(tumble_tests PRIVATE exact_containment_test.cpp ${blender_support_sources})
tumble_host_only(${blender_support_sources})
