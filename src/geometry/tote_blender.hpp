// geometry/tote_blender: the Gallay tote blender of SPEC.md section 2, a
// square bin with a flat lid on top of a pyramidal hopper with a closed
// outlet. Body frame: z up the bin (lid up), x and y along the bin walls,
// origin on the centre line at the bin/hopper junction. Metres.
#pragma once
#include "geometry/bounding_box.hpp"
#include "geometry/face_plane.hpp"
#include "geometry/solid.hpp"

#include <vector>

namespace tumble::geometry {

// Defaults are the assumed 14-litre vessel (the study gives no dimensions).
struct ToteParams {
  double bin_width = 0.250;     // side of the square bin section
  double bin_height = 0.155;    // bin from z = 0 to the lid at z = bin_height
  double hopper_height = 0.150; // hopper from z = 0 down to the outlet at -hopper_height
  double outlet_width = 0.075;  // side of the closed square outlet
};

// Throws InputError naming the "tote.*" parameter that is out of range.
void validate(const ToteParams& p);

// The free inner volume as a solid (negative inside the cavity). One convex
// polyhedron of 10 faces, so exact on both sides.
SolidPtr make_tote_cavity(const ToteParams& p);

// The cavity as a convex polyhedron: 12 vertices (lid, junction, outlet
// squares) and 10 faces as vertex loops: lid, outlet, four bin walls, four
// hopper walls.
struct CavityMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
};
CavityMesh tote_cavity_mesh(const ToteParams& p);

// The cavity's 10 face planes, in the order of tote_cavity_mesh's faces each as a point on it and its unit normal into the cavity. The
// cavity is their intersection, so inside it the distance to the walls is
// the least of the plane distances, and a sphere in an edge or a corner
// overlaps each face it touches (the "planes" vessel walls of a case).
std::vector<FacePlane> tote_face_planes(const ToteParams& p);

// The walls: the complement of the cavity, positive in the free volume,
// negative in (and beyond) the walls. Exact everywhere.
SolidPtr make_tote_walls(const ToteParams& p);

// W^2 H_bin + H_hop/3 (A1 + A2 + sqrt(A1 A2)), the prism plus the frustum
// volume (A1 = W^2, A2 = outlet_width^2). 14.03 L for the defaults.
double tote_volume_closed_form(const ToteParams& p);

// The cavity's axis-aligned box.
BoundingBox tote_bounds(const ToteParams& p);

}  // namespace tumble::geometry
