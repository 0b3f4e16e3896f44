// geometry/bohle_tote: a Bohle-type tote, a square bin with a flat lid on a
// conical hopper (a truncated cone down to a closed round outlet). Body
// frame as the Gallay tote's: z up the bin, x and y along the bin walls,
// origin on the centre line at the bin/hopper junction. Metres.
#pragma once
#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// Defaults are assumed: the Gallay tote's bin and hopper heights, the cone
// inscribed in the bin's floor.
struct BohleToteParams {
  double bin_width = 0.250;        // side of the square bin
  double bin_height = 0.155;       // junction (z = 0) to the lid
  double hopper_height = 0.150;    // junction down to the outlet
  double hopper_diameter = 0.250;  // the cone's top, at the junction; <= bin_width (a flat ledge in the corners)
  double outlet_diameter = 0.075;  // the closed round outlet; < hopper_diameter
};

// Throws InputError("geometry: bohle_tote.<param> ...").
void validate(const BohleToteParams& p);

// The walls as a union of pieces, each exact outside itself: the four
// quadrants beside the bin walls above the junction and the half-space over
// the lid (boxes reaching 100 vessel sizes away), and the region outside
// the cone below the junction (a revolved polygon, its ledge at z = 0). A
// union is exact outside, so the walls are exact in the free volume.
SolidPtr make_bohle_tote_walls(const BohleToteParams& p);

// W^2 H_bin + pi H_hop / 3 (R^2 + R r + r^2), R and r the cone's radii.
double bohle_tote_volume_closed_form(const BohleToteParams& p);

BoundingBox bohle_tote_bounds(const BohleToteParams& p);

// Bin walls, lid, the ledge (square minus the 96-gon of the cone's top),
// the cone and the outlet; vertices on the surface, normals inwards.
SurfaceMesh bohle_tote_surface(const BohleToteParams& p);

}  // namespace tumble::geometry
