# Geometry tests: host only, tagged [geometry].
set(geometry_test_sources
  test_solid_primitives.cpp
  test_vessel_shapes.cpp
  test_grid_accuracy.cpp
  test_grid_cache.cpp
  test_surface_export.cpp
  test_mesh_import.cpp
  test_mesh_solid.cpp
  test_mesh_walls.cpp
  test_body_clearance.cpp)
target_sources(tumble_tests PRIVATE ${geometry_test_sources})
tumble_host_only(${geometry_test_sources})
# The built-in vessels against their closed forms.
set(vessel_test_sources test_vessel_kinds.cpp)
target_sources(tumble_tests PRIVATE ${vessel_test_sources})
tumble_host_only(${vessel_test_sources})
