// geometry/mesh_vessel: a user's mesh as the vessel (mesh_vessel.hpp).
#include "geometry/mesh_vessel.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "geometry/grid_cache.hpp"
#include "geometry/mesh_solid.hpp"

namespace tumble::geometry {

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return hex;
}

MeshVesselParams load_mesh_vessel(const std::string& path, const MeshPlacement& placement) {
  MeshVesselParams p;
  p.path = path;
  p.placement = placement;
  const TriangleMesh file = read_mesh_file(path);  // first: its messages say what is wrong with the file
  p.content_hash = file_content_hash(path);
  p.mesh = std::make_shared<const TriangleMesh>(placed(file, placement));
  p.report = check_mesh(*p.mesh);
  return p;
}

SolidPtr make_mesh_vessel_walls(const MeshVesselParams& p) {
  if (!p.mesh) throw InputError("geometry: mesh vessel: no mesh loaded");
  return make_complement(make_mesh_solid(*p.mesh));
}

double mesh_vessel_volume(const MeshVesselParams& p) { return std::abs(p.report.signed_volume); }

BoundingBox mesh_vessel_bounds(const MeshVesselParams& p) { return p.report.bounds; }

SurfaceMesh mesh_vessel_surface(const MeshVesselParams& p) {
  SurfaceMesh m;
  if (!p.mesh) return m;
  m.vertices = p.mesh->vertices;
  // The surface's convention is counter-clockwise seen from the free side
  // (inside): an outward-facing mesh (positive signed volume) is flipped.
  const bool flip = p.report.signed_volume > 0;
  for (const auto& t : p.mesh->triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    if ((m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).norm() == 0.0) continue;
    m.triangles.push_back(flip ? std::array<int, 3>{t[0], t[2], t[1]} : t);
  }
  return m;
}

}  // namespace tumble::geometry
