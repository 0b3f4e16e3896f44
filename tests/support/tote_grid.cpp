// tests/support/tote_grid: see tote_grid.hpp. Host only (Eigen, geometry).
#include "support/tote_grid.hpp"

#include "geometry/sdf_grid.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::test {
namespace {

const geometry::SdfGrid& tote_grid() {
  static const geometry::SdfGrid g = [] {
    const geometry::ToteParams p;
    return geometry::voxelise(*geometry::make_tote_walls(p), geometry::tote_bounds(p), 0.002, 0.01);
  }();
  return g;
}

}  // namespace

ToteSize default_tote_size() {
  const geometry::ToteParams p;
  return {p.bin_width, p.bin_height, p.hopper_height};
}

const WallInput& tote_grid_wall() {
  static const WallInput w = [] {
    const geometry::SdfGrid& g = tote_grid();
    WallInput wall;
    wall.name = "tote";
    wall.spec.kind = WallKind::grid;
    wall.spec.grid = g.shape;
    wall.spec.containment = true;
    wall.phi = g.phi;
    wall.grad = g.grad;
    return wall;
  }();
  return w;
}

std::vector<geometry::GridSample> sample_tote_grid_on_host(const std::vector<Vec3>& points) {
  const geometry::SdfGrid& g = tote_grid();
  std::vector<geometry::GridSample> out;
  out.reserve(points.size());
  for (const Vec3& q : points) out.push_back(geometry::sample(g, Eigen::Vector3d(q.x, q.y, q.z)));
  return out;
}

}  // namespace tumble::test
