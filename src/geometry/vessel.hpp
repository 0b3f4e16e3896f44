// geometry/vessel: the vessel a blender case turns, one of the built-in
// shapes or a user's mesh, and what the rest of the program asks of it:
// the walls solid (positive in the free volume), the region its grid
// covers, its closed-form free volume, a surface for pictures and STL, the
// canonical text of the grid cache key, the default rotation axis and the
// pictures' extent. Also the tote with the baffle, as one solid.
#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/baffle.hpp"
#include "geometry/bohle_tote.hpp"
#include "geometry/double_cone.hpp"
#include "geometry/drum.hpp"
#include "geometry/mesh_vessel.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/surface_export.hpp"
#include "geometry/tote_blender.hpp"
#include "geometry/v_blender.hpp"

namespace tumble::geometry {

// One alternative per `[vessel] type`; ToteParams is "gallay_tote".
using VesselParams = std::variant<ToteParams, BohleToteParams, VBlenderParams, DoubleConeParams, DrumParams, MeshVesselParams>;

// "gallay_tote", "bohle_tote", "v_blender", "double_cone", "drum", "mesh".
std::string vessel_type(const VesselParams& v);

// Throws InputError("geometry: <type>.<param> ...") for a bad parameter.
void validate(const VesselParams& v);

// Negative in (and beyond) the walls, positive in the free volume; exact in
// the free volume for every built-in shape (see each one's header). A mesh
// with inside = "walls" has none (std::logic_error): voxelise_vessel.
SolidPtr make_vessel_walls(const VesselParams& v);

BoundingBox vessel_bounds(const VesselParams& v);

// The vessel's grid at this spacing over vessel_bounds grown by 5 spacings:
// the walls solid voxelised, or for a mesh enclosing the walls' material
// (inside = "walls") its cavity found on the grid (voxelise_mesh_walls).
SdfGrid voxelise_vessel(const VesselParams& v, double spacing);

double vessel_volume_closed_form(const VesselParams& v);

// The vessel's surface, normals into the free volume (pictures, snapshots,
// `tumble geometry`'s STL).
SurfaceMesh vessel_surface(const VesselParams& v);

// The grid cache key's text: the tote's lines as before (its cached grids
// keep their keys), the others "vessel.type=<type>" and their parameters;
// a mesh its file's content hash and its placement.
std::string canonical_text(const VesselParams& v);

// The rotation axis a blender of this kind turns about when the case gives
// none: [blender] axis_offset_deg (about z from x) and axis_height (z).
struct VesselAxis {
  double offset_deg = 0;
  double height = 0;
};
VesselAxis default_axis(const VesselParams& v);

// Side of the square pattern pictures, m: wide enough for the vessel turned
// any way about the axis centre, with a 25 % margin.
double picture_extent(const VesselParams& v, double axis_height);

// Walls of the vessel that stay still in the lab frame while it turns: the
// drum's fixed end plates (drum_end_plates; the same planes in the body
// frame, the axis being the drum's own), empty for every other vessel. The
// vessel's grid leaves them out (it is open there), so the free volume is
// free_volume(grid, these planes) and the fill keeps clear of them.
std::vector<FacePlane> vessel_fixed_planes(const VesselParams& v);
// Their surface (discs), normals into the free volume; empty if none.
SurfaceMesh vessel_fixed_surface(const VesselParams& v);

// The exact face planes of a polyhedral vessel ("planes" vessel walls):
// only the Gallay tote has them.
std::optional<std::vector<FacePlane>> vessel_face_planes(const VesselParams& v);

// Union of the walls and, when given, the baffle (checked to fit inside the
// tote). Both are exact in the free volume, so their union is too: the
// distance to the nearest of walls and baffle (solid.hpp).
SolidPtr make_vessel(const ToteParams& tote, const std::optional<BaffleParams>& baffle);

// The region a vessel grid must cover: the cavity's box (the baffle lies
// inside it).
BoundingBox vessel_bounds(const ToteParams& tote);

// Free volume of the closed forms: tote minus the baffle's material.
double vessel_volume_closed_form(const ToteParams& tote, const std::optional<BaffleParams>& baffle);

}  // namespace tumble::geometry
