// geometry/baffle: the n-bladed baffle of SPEC.md section 2, a cylindrical
// shaft with flat blades fixed on it, in the tote's body frame. Metres.
#pragma once
#include <vector>

#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry {

// Defaults: the study's five blades, 6 mm thick, 50 mm wide; shaft 10 mm
// (assumed) along x at half the default bin height, spanning the default
// bin from wall to wall. blade_length 0.200 is an assumed default inside the
// study's 0.100..0.240 range.
struct BaffleParams {
  int n_blades = 5;
  double blade_width = 0.050;      // radial extent, measured from the shaft axis
  double blade_thickness = 0.006;
  double blade_length = 0.200;     // along the shaft
  double blade_offset = 0.0;       // centre of the blades along the axis, from shaft_centre
  double shaft_diameter = 0.010;
  double shaft_length = 0.250;     // total; the default spans the default bin
  Eigen::Vector3d shaft_centre{0.0, 0.0, 0.0775};
  Eigen::Vector3d shaft_axis{1.0, 0.0, 0.0};  // any non-zero length
  // Angle of the first blade about the shaft axis (right-handed), from the
  // reference direction: +z made perpendicular to the axis (or +x if the
  // axis is along z). Blade k is at phase_deg + k * 360 / n_blades.
  double phase_deg = 0.0;
};

// The defaults placed in a given tote: shaft at half the bin height, spanning
// the bin from wall to wall along x.
BaffleParams default_baffle_for(const ToteParams& tote);

// Throws InputError naming the "baffle.*" parameter that is out of range.
void validate(const BaffleParams& p);
// Also checks that the shaft ends and every blade corner lie inside the tote
// cavity (blades may touch the walls, not cross them).
void validate_fits(const BaffleParams& p, const ToteParams& tote);

// Unit direction from the shaft axis along blade k (k = 0..n_blades-1).
std::vector<Eigen::Vector3d> blade_directions(const BaffleParams& p);

// Union of the shaft and the blades: negative in the material, positive in
// free space, exact in free space (a union, see solid.hpp). Each blade is a
// plate from the shaft axis out to blade_width, so its inner part is buried
// in the shaft.
SolidPtr make_baffle(const BaffleParams& p);

BoundingBox baffle_bounds(const BaffleParams& p);

// pi r^2 L_shaft + n L_blade (w t - A), where A is the blade section inside
// the shaft: the strip |y| <= a = min(t/2, r), 0 <= x <= sqrt(r^2 - y^2),
// A = a sqrt(r^2 - a^2) + r^2 asin(a / r). Exact when neighbouring blades
// meet only inside the shaft, t / (2 sin(pi/n)) <= r. Otherwise their overlap
// outside the shaft is counted twice: for the defaults the rhombus where two
// blades cross reaches t / (2 sin 36 deg) = 5.10 mm against r = 5 mm, and
// the double-counted tip is about n L h^2 tan(pi/n) with h = 0.10 mm, i.e.
// 8e-9 m^3 or 3e-5 of the volume.
double baffle_volume_closed_form(const BaffleParams& p);

}  // namespace tumble::geometry
