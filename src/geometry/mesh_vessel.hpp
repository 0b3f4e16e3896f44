// geometry/mesh_vessel: a user's CAD vessel, a closed triangle surface
// (geometry/triangle_mesh: STL or OBJ) placed into the body frame, whose
// inside is the free volume; its walls are the complement of the mesh's
// solid (geometry/mesh_solid). Host only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"
#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry {

struct MeshVesselParams {
  std::string path;            // the file, as the case resolves it (relative to the case file)
  MeshPlacement placement;     // scale (file unit in m), rotation_deg, translation
  std::string content_hash;    // FNV-1a of the file's bytes, hex: the grid cache key follows the content
  std::shared_ptr<const TriangleMesh> mesh;  // placed, body frame; shared, immutable
  MeshReport report;           // check_mesh of the placed mesh
};

// Reads, places and checks the file (not yet against a grid spacing:
// require_usable does that). Throws InputError naming the file.
MeshVesselParams load_mesh_vessel(const std::string& path, const MeshPlacement& placement);

// 16 hex digits of FNV-1a over the file's bytes; InputError if unreadable.
std::string file_content_hash(const std::string& path);

SolidPtr make_mesh_vessel_walls(const MeshVesselParams& p);

// The volume the mesh encloses (divergence theorem, |signed volume|): the
// mesh's own closed form.
double mesh_vessel_volume(const MeshVesselParams& p);

BoundingBox mesh_vessel_bounds(const MeshVesselParams& p);

// The placed mesh itself, its triangles turned to face the inside (the free
// volume) when the mesh is inverted; degenerate triangles left out.
SurfaceMesh mesh_vessel_surface(const MeshVesselParams& p);

}  // namespace tumble::geometry
