// geometry/mesh_solid: a triangle surface as a Solid (see the header).
#include "geometry/mesh_solid.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/mesh_topology.hpp"
#include "geometry/mesh_tree.hpp"

namespace tumble::geometry {
namespace {

class MeshSolid final : public Solid {
 public:
  explicit MeshSolid(std::vector<detail::Triangle> triangles) : tree_(std::move(triangles)) {}

  double distance(const Eigen::Vector3d& p) const override {
    const double d = std::sqrt(tree_.squared_distance(p));
    return winding(p) > 0.5 ? -d : d;
  }

  // |w|: a surface the repairs of make_mesh_solid left inverted in part
  // (two shells of opposite orientation side by side) still counts as
  // inside, at -1.
  double winding(const Eigen::Vector3d& p) const { return std::abs(tree_.winding_number(p)); }

 private:
  detail::MeshTree tree_;
};

}  // namespace

SolidPtr make_mesh_solid(const TriangleMesh& mesh) {
  // Orientation repair before the winding number sees the triangles. A
  // triangle facing against most of its patch (detail::mesh_topology) is
  // turned round: left as it is, its solid angle would pull w towards 0
  // within about its own size of it, and points just inside it would come
  // out as outside. Whole patches are not re-oriented against each other:
  // the inner shell of a hollow body rightly faces into its cavity. Last,
  // if the total signed volume is negative (an inverted export), every
  // triangle is turned, so that w is +1 inside.
  const detail::MeshTopology top = detail::mesh_topology(mesh);
  std::vector<detail::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  double six_v = 0.0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (!mesh.vertices.empty()) origin = mesh.vertices[0];
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    detail::Triangle tri{mesh.vertices[mesh.triangles[t][0]], mesh.vertices[mesh.triangles[t][1]],
                         mesh.vertices[mesh.triangles[t][2]]};
    if (detail::is_degenerate(tri[0], tri[1], tri[2])) continue;
    if (top.minority[t]) std::swap(tri[1], tri[2]);
    six_v += (tri[0] - origin).dot((tri[1] - origin).cross(tri[2] - origin));
    triangles.push_back(tri);
  }
  if (triangles.empty())
    throw InputError("geometry: the mesh has no triangles of non-zero area (" + std::to_string(mesh.triangles.size()) +
                     " triangles in all)");
  if (six_v < 0.0)
    for (auto& tri : triangles) std::swap(tri[1], tri[2]);
  return std::make_shared<MeshSolid>(std::move(triangles));
}

double winding_number(const Solid& mesh_solid, const Eigen::Vector3d& p) {
  const auto* m = dynamic_cast<const MeshSolid*>(&mesh_solid);
  if (!m) throw std::invalid_argument("geometry: winding_number needs a solid made by make_mesh_solid");
  return m->winding(p);
}

}  // namespace tumble::geometry
