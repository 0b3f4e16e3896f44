// app/blender_pictures: the radial and axial pattern pictures of a blender
// run (SPEC.md section 5): at which revolutions they are taken and how they
// are framed (one square view, the same for every picture of a run, wide
// enough for the whole tote at any orientation). The drawing itself is
// analysis/pattern_picture's. Host only, no Kokkos.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "integration/checkpoint_data.hpp"
#include "model/rotation_schedule.hpp"

namespace tumble::app {

// The case's pictures_at, or {0, half-way, end} when it lists none.
std::vector<double> picture_revolutions(const config::BlenderConfig& b);

// Side of the square view, m: the tote's larger section (bin width, or bin
// plus hopper height) times sqrt(2), the longest it can show when turned,
// with a 25 % margin.
double picture_extent(const geometry::ToteParams& tote);

// Writes <dir>/radial_revNN.NNN.png and <dir>/axial_revNN.NNN.png from body-
// frame positions `body` (in h's order) and h's species and radii.
void write_pictures(const std::vector<std::array<double, 3>>& body, const HostParticles& h,
                    const RotationSchedule& rotation, const config::BlenderConfig& b, double revolutions,
                    const std::string& dir);

}  // namespace tumble::app
