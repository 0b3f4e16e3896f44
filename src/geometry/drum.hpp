// geometry/drum: a horizontal rotating drum, a closed cylinder about the
// body x axis (the rotation axis), centred on the origin, with optional
// lifters: rectangular bars along the inner wall. Body frame, metres.
#pragma once
#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// Defaults are assumed (a small laboratory drum; no study gives one).
struct DrumParams {
  double radius = 0.100;         // inner radius
  double length = 0.150;         // inner length along x, cap to cap
  bool end_caps = true;          // closed ends (turning with the drum); false is refused (see validate)
  int lifters = 0;               // bars along the wall, equally spaced, the first at the bottom (-z)
  double lifter_height = 0.015;  // radial extent from the wall inwards
  double lifter_width = 0.010;   // across the bar, perpendicular to its radius
};

// Throws InputError("geometry: drum.<param> ...") for a bad parameter,
// lifters that overlap or reach the axis, or open ends.
void validate(const DrumParams& p);

// The walls: the complement of the cylinder united with the lifter bars
// (each a box from radius - lifter_height outwards, buried in the wall and
// in both caps). A union of solids exact outside themselves, so exact in the
// free volume, where the beads are (solid.hpp).
SolidPtr make_drum_walls(const DrumParams& p);

// pi R^2 L - n L A, A the section of one bar inside the circle: the strip
// |y| <= w/2, x >= R - h under the arc, A = a sqrt(R^2 - a^2) + R^2 asin(a/R)
// - 2 a (R - h) with a = w/2.
double drum_volume_closed_form(const DrumParams& p);

BoundingBox drum_bounds(const DrumParams& p);

// The cylinder and caps as a 96-sided prism (vertices on the surface) and
// each lifter as a closed box from its inner face to the chord where its
// corners meet the wall. Normals into the free volume.
SurfaceMesh drum_surface(const DrumParams& p);

}  // namespace tumble::geometry
