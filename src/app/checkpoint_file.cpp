#include "app/checkpoint_file.hpp"

#include "io/array_bundle.hpp"

namespace tumble::app {

void write_checkpoint(const std::string& path, const SimulationCheckpoint& c, const RunProgress& progress) {
  io::ArrayBundle b;
  const HostParticles& p = c.particles;
  b.set_doubles("x", p.x, 3);
  b.set_doubles("v", p.v, 3);
  b.set_doubles("w", p.w, 3);
  b.set_doubles("force", p.force, 3);
  b.set_doubles("torque", p.torque, 3);
  b.set_doubles("radius", p.radius, 1);
  b.set_int32s("material", std::vector<std::int32_t>(p.material.begin(), p.material.end()), 1);
  b.set_int32s("species", std::vector<std::int32_t>(p.species.begin(), p.species.end()), 1);
  b.set_int64s("id", p.id, 1);
  b.set_doubles("rolling", c.rolling, 1);
  b.set_doubles("inv_mass", c.inv_mass, 1);
  b.set_doubles("inv_inertia", c.inv_inertia, 1);
  b.set_int32s("list_offsets", std::vector<std::int32_t>(c.list_offsets.begin(), c.list_offsets.end()), 1);
  b.set_int32s("list_partners", std::vector<std::int32_t>(c.list_partners.begin(), c.list_partners.end()), 1);
  b.set_doubles("list_history", c.list_history, 3);
  b.set_doubles("x_at_build", c.x_at_build, 3);
  b.set_doubles("wall_history", c.wall_history, 3);
  b.double_attributes["time"] = c.time;
  b.double_attributes["rotation_start"] = progress.rotation_start;
  b.int64_attributes["step"] = c.step;
  b.int64_attributes["list_builds"] = c.list_builds;
  b.int64_attributes["n"] = p.n;
  b.string_attributes["phase"] = progress.phase;
  b.string_attributes["case"] = progress.case_text;
  b.string_attributes["backend"] = progress.backend;
  b.string_attributes["format"] = "tumble checkpoint 1";
  io::write_bundle(path, b);
}

SimulationCheckpoint read_checkpoint(const std::string& path, RunProgress& progress) {
  const io::ArrayBundle b = io::read_bundle(path, "checkpoint");
  SimulationCheckpoint c;
  const std::size_t n = static_cast<std::size_t>(b.int64_attribute("n"));
  HostParticles& p = c.particles;
  p.n = static_cast<int>(n);
  p.x = b.doubles("x", n, 3);
  p.v = b.doubles("v", n, 3);
  p.w = b.doubles("w", n, 3);
  p.force = b.doubles("force", n, 3);
  p.torque = b.doubles("torque", n, 3);
  p.radius = b.doubles("radius", n, 1);
  const auto& mat = b.int32s("material", n, 1);
  const auto& sp = b.int32s("species", n, 1);
  p.material.assign(mat.begin(), mat.end());
  p.species.assign(sp.begin(), sp.end());
  p.id = b.int64s("id", n, 1);
  c.rolling = b.doubles("rolling", n, 1);
  c.inv_mass = b.doubles("inv_mass", n, 1);
  c.inv_inertia = b.doubles("inv_inertia", n, 1);
  const auto& off = b.int32s("list_offsets", n + 1, 1);
  c.list_offsets.assign(off.begin(), off.end());
  const auto& partners = b.int32_table("list_partners", 1).values;
  c.list_partners.assign(partners.begin(), partners.end());
  c.list_history = b.doubles("list_history", c.list_partners.size(), 3);
  c.x_at_build = b.doubles("x_at_build", n, 3);
  c.wall_history = b.double_table("wall_history", 3).values;
  c.time = b.double_attribute("time");
  c.step = b.int64_attribute("step");
  c.list_builds = b.int64_attribute("list_builds");
  progress.phase = b.string_attribute("phase");
  progress.rotation_start = b.double_attribute("rotation_start");
  progress.case_text = b.string_attribute("case");
  progress.backend = b.string_attribute("backend");
  return c;
}

}  // namespace tumble::app
