// Shared by the case_*_test files: a small valid explicit case, text
// surgery on it, and the line a snippet sits on (so that no test hard-codes
// a line number).
#pragma once
#include "tumble/source_paths.hpp"
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace tumble::config::testing {

// Two glass spheres approaching head-on (SPEC.md section 1's check: R = 10
// mm, E = 48 GPa, nu = 0.2, rho = 2800, 10 m/s each).
inline const std::string two_spheres = R"(# two glass spheres, head-on
[simulation]
duration = 1e-3
time_step = 1e-7
gravity = [0, 0, 0]

[[material]]
name = "glass"
density = 2800
youngs_modulus = 48e9
poisson_ratio = 0.2

[contact.particle_particle]
friction = 0.3
rolling_friction = 0.01
restitution = 0.9

[[particle]]
position = [-0.0101, 0, 0]
velocity = [10, 0, 0]
radius = 0.01
material = "glass"

[[particle]]
position = [0.0101, 0, 0]
velocity = [-10, 0, 0]
radius = 0.01
material = "glass"
species = 1

[output]
trajectory_ids = [0, 1]
)";

// The smallest valid blender case: every table at its defaults.
inline const std::string small_blender = R"([[material]]
name = "glass"
density = 2500
youngs_modulus = 2.16e6
poisson_ratio = 0.3

[contact.particle_particle]
friction = 0.3
rolling_friction = 0.01
restitution = 0.9

[contact.particle_wall]
friction = 0.3
rolling_friction = 0.01
restitution = 0.9

[blender]
wall_material = "glass"

[fill]
count = 1000
particle_material = "glass"
)";

// `text` with the first occurrence of `from` replaced; throws if absent so
// a stale snippet fails the test loudly.
inline std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// ":<line>:" of the first line of `text` containing `snippet`, as the
// messages print it after the file name.
inline std::string line_tag(const std::string& text, const std::string& snippet) {
  const auto at = text.find(snippet);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + snippet + "'");
  std::size_t line = 1;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') ++line;
  return ":" + std::to_string(line) + ":";
}

inline std::string write_case(const std::string& file, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(TUMBLE_TEST_TMP) / "config";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / file).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace tumble::config::testing
