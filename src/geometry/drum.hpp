// geometry/drum: a horizontal rotating drum, a cylinder about the body x
// axis (the rotation axis), centred on the origin, with optional lifters:
// rectangular bars along the inner wall. Its two ends are closed either by
// caps turning with it or by flat plates that stay still in the lab frame
// (the glass end windows of rotating-drum experiments). Body frame, metres.
#pragma once
#include <vector>

#include "geometry/bounding_box.hpp"
#include "geometry/face_plane.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// How the drum's ends are closed. An open drum (no ends) is not offered:
// its beads would run out, and discharge is not modelled.
enum class DrumEnds {
  turning,  // caps that are part of the drum and turn with it
  fixed,    // flat plates at x = +-length/2, at rest in the lab frame
};

// Defaults are assumed (a small laboratory drum; no study gives one).
struct DrumParams {
  double radius = 0.100;         // inner radius
  double length = 0.150;         // inner length along x, cap to cap
  DrumEnds ends = DrumEnds::turning;  // [vessel] end_caps: true / "turning" or "fixed"
  int lifters = 0;               // bars along the wall, equally spaced, the first at the bottom (-z)
  double lifter_height = 0.015;  // radial extent from the wall inwards
  double lifter_width = 0.010;   // across the bar, perpendicular to its radius
};

// Throws InputError("geometry: drum.<param> ...") for a bad parameter or
// lifters that overlap or reach the axis.
void validate(const DrumParams& p);

// The turning walls: the complement of the cylinder united with the lifter
// bars (each a box from radius - lifter_height outwards, buried in the wall
// and in both caps). A union of solids exact outside themselves, so exact in
// the free volume, where the beads are (solid.hpp). With fixed ends the
// cylinder and the bars run on a drum length past each end
// (drum_shell_overhang), beyond the box of any vessel grid (whose margin is
// 5 spacings, so spacings below length / 5): the grid then has open ends,
// and the end plates (drum_end_plates) are the only walls there.
SolidPtr make_drum_walls(const DrumParams& p);

// How far the shell of a drum with fixed ends runs past each plate, m.
double drum_shell_overhang(const DrumParams& p);

// The fixed end plates: the planes x = -length/2 (normal +x) and x =
// +length/2 (normal -x), each a point on it and its unit normal into the
// free volume; empty for turning caps. Perpendicular to the drum's axis
// and centred on it, so the same planes in the body and the lab frame
// whenever the drum turns about its own axis (config checks that it does).
std::vector<FacePlane> drum_end_plates(const DrumParams& p);

// pi R^2 L - n L A, A the section of one bar inside the circle: the strip
// |y| <= w/2, x >= R - h under the arc, A = a sqrt(R^2 - a^2) + R^2 asin(a/R)
// - 2 a (R - h) with a = w/2.
double drum_volume_closed_form(const DrumParams& p);

BoundingBox drum_bounds(const DrumParams& p);

// The cylinder and caps as a 96-sided prism (vertices on the surface) and
// each lifter as a closed box from its inner face to the chord where its
// corners meet the wall. Normals into the free volume. With fixed ends the
// prism has no caps (an open tube from plate to plate):
// drum_end_plates_surface gives them, and the two together are closed.
SurfaceMesh drum_surface(const DrumParams& p);

// The fixed end plates as two 96-gon discs (a fan about the axis) of the
// drum's radius, normals into the free volume; empty for turning caps.
SurfaceMesh drum_end_plates_surface(const DrumParams& p);

}  // namespace tumble::geometry
