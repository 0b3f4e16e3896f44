# config: case files (TOML via toml++) read into plain host structs and, for
# explicit cases, into an integration::Model. Host only; every user error is
# an InputError naming the file, the line and the key.
set(config_sources
  toml_text.cpp
  case_reader.cpp
  case_overrides.cpp
  unknown_keys.cpp
  case_file.cpp
  case_materials.cpp
  case_simulation.cpp
  case_bodies.cpp
  case_blender.cpp
  case_vessel.cpp
  case_mesh_bodies.cpp
  placement_checks.cpp
  model_builder.cpp
  case_diff.cpp
  grid_cache_dir.cpp)
target_sources(tumble_host PRIVATE ${config_sources})
tumble_host_only(${config_sources})
