// geometry/mesh_vessel: a user's CAD vessel, a closed triangle surface
// (geometry/triangle_mesh: STL or OBJ) placed into the body frame. Either
// its inside is the free volume (inside = "free"), and its walls are the
// complement of the mesh's solid (geometry/mesh_solid), or its inside is the
// vessel's material, a body with wall thickness (inside = "walls"), and the
// free volume is the cavity the material encloses, found on the grid by a
// flood fill (voxelise_mesh_walls). Host only.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "geometry/bounding_box.hpp"
#include "geometry/sdf_grid.hpp"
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
  bool walls_inside = false;   // inside = "walls": the mesh encloses the vessel's material, the cavity is free
};

// Reads, places and checks the file (not yet against a grid spacing:
// require_usable does that). Throws InputError naming the file.
MeshVesselParams load_mesh_vessel(const std::string& path, const MeshPlacement& placement);

// 16 hex digits of FNV-1a over the file's bytes; InputError if unreadable.
std::string file_content_hash(const std::string& path);

// The walls as a solid, for inside = "free" only (std::logic_error
// otherwise: walls enclosing a cavity are a grid, voxelise_mesh_walls).
SolidPtr make_mesh_vessel_walls(const MeshVesselParams& p);

// inside = "walls": the vessel grid over `region` grown by `margin` (as
// voxelise lays it out). The material is where the mesh's winding number
// exceeds 1/2 (make_mesh_solid); the exterior is every other node that a
// 6-connected walk through non-material nodes reaches from the node box's
// faces (the margin keeps the mesh off them); the cavity is what is left,
// less pockets of at most mesh_cavity_pocket_nodes nodes, which can hold no
// bead and become walls. phi is the distance d to the mesh in the cavity
// (exact); elsewhere, material and exterior alike, it is -d, or -t where t
// exceeds d by more than a spacing, t the distance to the cavity through
// the tangent plane at the nearest
// cavity node c, t = (x - c).n - phi(c), n the cavity's outward normal at c
// (c from the exact Euclidean feature transform of Felzenszwalb and
// Huttenlocher 2012, "Distance transforms of sampled functions", Theory of
// Computing 8, sec. 2-3, one axis at a time). That is -d beside the inner
// wall, where the nearest mesh point bounds the cavity (exact: the wall the
// beads touch), and about minus the distance through the wall at the outer
// skin: -d alone would come up to 0 there without crossing it, and the free
// volume's erf step would count half of a layer about h thick around the
// whole vessel. Throws InputError("geometry: mesh vessel: ...")
// when the mesh encloses no cavity, or more than one larger than a pocket
// (each with its volume and centre).
SdfGrid voxelise_mesh_walls(const MeshVesselParams& p, const BoundingBox& region, double spacing, double margin);
inline constexpr long mesh_cavity_pocket_nodes = 8;

// inside = "free": the volume the mesh encloses (divergence theorem,
// |signed volume|), the mesh's own closed form. inside = "walls": the
// cavity's, the |signed volume| of the mesh's connected patches oriented
// against the whole (the inner shells, facing into the cavity once the
// whole faces outwards).
double mesh_vessel_volume(const MeshVesselParams& p);

BoundingBox mesh_vessel_bounds(const MeshVesselParams& p);

// The placed mesh itself, its triangles turned to face the free volume
// (inside = "free": its inside; "walls": out of the material, into the
// cavity and the space around the vessel); degenerate triangles left out.
SurfaceMesh mesh_vessel_surface(const MeshVesselParams& p);

}  // namespace tumble::geometry
