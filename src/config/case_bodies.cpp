// [[particle]] and [[wall]] of an explicit case. Material names become
// indices into CaseConfig::materials; each entry's location is kept in
// CaseConfig::sources for the placement checks of the model builder.
#include <algorithm>
#include <cmath>

#include "config/case_sections.hpp"
#include "core/error.hpp"

namespace tumble::config::detail {

void read_particles(const Section& root, CaseConfig& c) {
  const std::vector<Section> entries = root.tables("particle");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Section& s = entries[i];
    ParticleSpec p;
    p.x = s.required_vec3("position");
    p.v = s.vec3("velocity", p.v);
    p.w = s.vec3("angular_velocity", p.w);
    p.radius = s.required_number("radius", Range::above(0));
    p.material = resolve_particle_material(s, "material", c);
    p.species = static_cast<int>(s.integer("species", 0, 0, 1));
    c.particles.push_back(p);
    c.sources.where["particle." + std::to_string(i)] = s.where();
  }
}

void read_walls(const Section& root, CaseConfig& c) {
  const std::vector<Section> entries = root.tables("wall");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Section& s = entries[i];
    const std::string type = s.required_string("type");
    if (type != "plane")
      s.fail("type", "must be \"plane\" (the only wall of an explicit case; a vessel comes from [blender])");
    WallInput w;
    w.name = s.string("name", "wall " + std::to_string(i));
    w.spec.kind = WallKind::plane;
    w.spec.point = s.required_vec3("point");
    const Vec3 n = s.required_vec3("normal");
    // Scale first so that squaring cannot overflow for absurd components.
    const double big = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (!(big > 0.0)) s.fail("normal", "must not be the zero vector (it points into the free side)");
    const Vec3 scaled = (1.0 / big) * n;
    w.spec.normal = (1.0 / norm(scaled)) * scaled;
    w.spec.material = resolve_material(s, "material", c);
    c.walls.push_back(w);
    c.sources.where["wall." + std::to_string(i)] = s.where() + " '" + w.name + "'";
  }
}

}  // namespace tumble::config::detail
