# geometry: host-side solids (exact signed distances), the tote blender and
# baffle shapes, users' triangle meshes (read through assimp) as solids,
# voxelisation into signed-distance grids, the grid cache and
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
  material_volume.cpp
  body_clearance.cpp
  canonical_text.cpp
  grid_cache.cpp
  zero_surface.cpp
  exact_surfaces.cpp
  stl_export.cpp
  triangle_mesh.cpp
  mesh_topology.cpp
  mesh_check.cpp
  mesh_tree.cpp
  mesh_solid.cpp
  slice_png.cpp)
target_sources(tumble_host PRIVATE ${geometry_sources})
tumble_host_only(${geometry_sources})
# assimp reads users' meshes (triangle_mesh.cpp). PRIVATE: its headers stay in
# that one file; a static tumble_host still passes the library to the link.
target_link_libraries(tumble_host PRIVATE assimp::assimp)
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
