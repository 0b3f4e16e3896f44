// app/blender_pictures: the radial and axial pattern pictures of a blender
// run (SPEC.md section 5): at which revolutions they are taken, how they
// are framed (one square view, the same for every picture of a run, wide
// enough for the whole vessel at any orientation) and labelled (the run, the
// revolution and time, the plane, the vessel and baffle outline in it, a
// scale bar, the species colours). The drawing itself is analysis/
// pattern_picture's, section_outline's and pattern_figure's. Host only.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "geometry/surface_export.hpp"
#include "integration/checkpoint_data.hpp"
#include "model/rotation_schedule.hpp"

namespace tumble::app {

// A surface of the turning body, exact (geometry/exact_surfaces), body frame:
// shown with the particles in the snapshots, cut by the pictures' planes.
// A [[body]] that is fixed (rotating = false) is in the lab frame instead:
// the snapshots show it unturned, the body-frame pictures leave it out.
// The drum's fixed end plates ("end plates") are fixed too, but the turn
// about the axis maps them onto themselves, so the pictures draw them (in
// the vessel's colour).
struct BodySurface {
  std::string name;  // "vessel", "end plates", "baffle" or a [[body]]'s name
  geometry::SurfaceMesh mesh;
  bool rotating = true;
  bool on_axis = false;  // fixed, but the same in the body frame: drawn in the pictures
};
std::vector<BodySurface> body_surfaces(const config::BlenderConfig& b);
// A surface's name as a file and snapshot name: what is not a letter or a
// digit becomes '_' ("body 0" -> "body_0"; io/snapshots takes no other).
std::string surface_file_stem(const std::string& name);

// The case's pictures_at, or {0, half-way, end} when it lists none.
std::vector<double> picture_revolutions(const config::BlenderConfig& b);

// Side of the square view, m (geometry::picture_extent): for the tote its
// larger section (bin width, or bin plus hopper height) times sqrt(2), the
// longest it can show when turned, with a 25 % margin; for another vessel
// twice its box's farthest corner from the axis centre, with 25 %.
double picture_extent(const config::BlenderConfig& b);

// What the pictures say besides the beads.
struct PictureLabels {
  std::string title;  // the run: its case and what differs from the file
  double time = 0;    // simulated time, s
  const std::vector<BodySurface>& surfaces;
};

// Writes <dir>/radial_revNN.NNN.png and <dir>/axial_revNN.NNN.png from body-
// frame positions `body` (in h's order) and h's species and radii, each
// with its layer and gnuplot script in <dir>/layers/. Returns "" or, when a
// figure could not be labelled (no gnuplot), why (the bare picture is
// written then).
std::string write_pictures(const std::vector<std::array<double, 3>>& body, const HostParticles& h,
                           const RotationSchedule& rotation, const config::BlenderConfig& b, double revolutions,
                           const PictureLabels& labels, const std::string& dir);

}  // namespace tumble::app
