// [[body]]: extra bodies of a blender case from the user's meshes
// (docs/case-format.md). Each is read, placed and checked like a mesh
// vessel (read_placed_mesh), against the grid spacing, and must lie inside
// the vessel's box: its grid is sampled only there, and a body outside the
// vessel could never touch a bead.
#include <set>

#include "config/case_sections.hpp"
#include "core/error.hpp"

namespace tumble::config::detail {

void read_mesh_bodies(const Section& root, BlenderConfig& bc, double h, CaseConfig& c) {
  const std::vector<Section> entries = root.tables("body");
  const geometry::BoundingBox box = geometry::vessel_bounds(bc.vessel);
  std::set<std::string> names = {"vessel", "baffle"};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Section& s = entries[i];
    MeshBodyConfig body;
    body.where = s.where();
    body.name = s.string("name", "body " + std::to_string(i));
    if (body.name.empty()) s.fail("name", "must not be empty");
    if (!names.insert(body.name).second)
      s.fail("name", "is already taken (by the vessel, the baffle or another [[body]]): give each body its own name");
    body.mesh = read_placed_mesh(s, c);
    body.rotating = s.boolean("rotating", true);
    body.material_index = s.has("material") ? resolve_material(s, "material", c) : bc.wall_material_index;
    const geometry::BoundingBox& b = body.mesh.report.bounds;
    if (!geometry::contains(box, b.lo) || !geometry::contains(box, b.hi)) {
      auto mm = [](const Eigen::Vector3d& p) {
        return "(" + format_number(p.x() * 1e3) + ", " + format_number(p.y() * 1e3) + ", " + format_number(p.z() * 1e3) + ")";
      };
      s.fail("mesh", "the placed body spans " + mm(b.lo) + " to " + mm(b.hi) + " mm, outside the vessel's box " +
                         mm(box.lo) + " to " + mm(box.hi) + " mm: check scale (the file's unit in m), translation "
                         "and rotation_deg");
    }
    std::vector<std::string> warnings;
    geometry::require_usable(body.mesh.report, h, s.where("mesh"), warnings);
    for (std::string& w : warnings) c.warnings.push_back(std::move(w));
    bc.bodies.push_back(std::move(body));
  }
}

}  // namespace tumble::config::detail
