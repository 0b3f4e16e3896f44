# geometry: host-side solids (exact signed distances), the tote blender and
# baffle shapes, voxelisation into signed-distance grids, the grid cache and
# pictures of grids. Host only (Eigen, OpenMP; never Kokkos); the cache files
# and slice PNGs go through io/ (array bundles, png_file). grid_sampling.hpp
# is the one header device code includes.
set(geometry_sources
  solid_primitives.cpp
  convex_polyhedron.cpp
  solid_csg.cpp
  tote_blender.cpp
  baffle.cpp
  vessel.cpp
  sdf_grid.cpp
  canonical_text.cpp
  grid_cache.cpp
  zero_surface.cpp
  exact_surfaces.cpp
  stl_export.cpp
  slice_png.cpp)
target_sources(tumble_host PRIVATE ${geometry_sources})
tumble_host_only(${geometry_sources})
# The vessels a blender case may turn (geometry/vessel.hpp), one file each.
set(vessel_sources
  solid_revolved.cpp
  bohle_tote.cpp
  v_blender.cpp
  double_cone.cpp
  drum.cpp
  mesh_vessel.cpp)
target_sources(tumble_host PRIVATE ${vessel_sources})
tumble_host_only(${vessel_sources})
