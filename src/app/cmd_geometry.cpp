// app/cmd_geometry: `tumble geometry CASE` builds (or loads from the cache)
// the vessel and baffle grids of a blender case, prints the inner volume
// against the closed form and writes the zero surfaces (VTK, for ParaView)
// and slice pictures, so a user can see what the particles will see. A
// folder that already holds files is refused unless --overwrite.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "analysis/pattern_figure.hpp"
#include "app/blender_pictures.hpp"
#include "app/blender_setup.hpp"
#include "app/commands.hpp"
#include "app/run_directory.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/stl_export.hpp"
#include "geometry/surface_export.hpp"
#include "geometry/vessel.hpp"

namespace tumble::app {
namespace {

// A slice labelled as the pattern pictures are: axes in mm, which grid and
// which plane, a scale bar and the colours' meaning; the bare slice and the
// gnuplot script in <dir>/layers/. Returns "" or why it has no labels.
std::string write_labelled_slice(const geometry::SdfGrid& g, const char* grid_name, int axis, double position,
                                 int pixels_per_cell, const std::string& title, const std::string& path) {
  static const char* names[3] = {"x", "y", "z"};
  const geometry::SlicePicture s = geometry::render_slice(g, axis, position, pixels_per_cell, path);
  analysis::FigureText text;
  char where[160];
  std::snprintf(where, sizeof where, "%s grid, section %s = %.1f mm (body frame; grid spacing %.3g mm)", grid_name,
                names[axis], position * 1e3, g.shape.spacing * 1e3);
  text.title_lines = {title, where};
  text.x_label = names[s.u_axis];
  text.y_label = names[s.v_axis];
  text.keys = {{"solid (phi < 0)", {geometry::kSliceSolid[0], geometry::kSliceSolid[1], geometry::kSliceSolid[2]},
                analysis::KeyMark::square},
               {"zero contour (phi = 0)",
                {geometry::kSliceContour[0], geometry::kSliceContour[1], geometry::kSliceContour[2]},
                analysis::KeyMark::line}};
  const analysis::FigureFrame frame{s.step * 1e3, s.u_min * 1e3, s.v_min * 1e3};
  std::string why;
  return analysis::write_pattern_figure(s.image, frame, text, path, &why) ? "" : why;
}

struct GeometryOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool overwrite = false;
} geometry_options;

int run_geometry() {
  const auto& o = geometry_options;
  const config::CaseConfig c = config::read_case(o.case_path, o.overrides);
  if (!c.blender) throw InputError(c.path + ": `tumble geometry` needs a blender case ([blender] table)");
  const std::string dir = o.out_dir.empty() ? default_run_directory(o.case_path) + "-geometry" : o.out_dir;
  std::error_code ec;
  if (!o.overwrite && std::filesystem::is_directory(dir, ec) && !std::filesystem::is_empty(dir, ec))
    throw InputError(dir + " exists and is not empty; give --overwrite to replace what tumble geometry wrote there, "
                     "or a new --out");
  const VesselGrids g = make_vessel_grids(c);
  for (const std::string& line : g.cache_notes) std::printf("%s\n", line.c_str());
  make_directories(dir);
  const std::vector<geometry::FacePlane> fixed_planes = geometry::vessel_fixed_planes(c.blender->vessel);
  const double vessel = geometry::free_volume(g.vessel, fixed_planes);
  const double baffle = g.has_baffle ? geometry::solid_volume(g.baffle) : 0.0;
  const double taken = material_volume(g);  // the baffle's and the [[body]]s' union, as the run's free volume takes it off
  std::printf("vessel grid: %d x %d x %d nodes, spacing %.4g mm, %.1f MiB\n", g.vessel.shape.n[0], g.vessel.shape.n[1],
              g.vessel.shape.n[2], g.vessel.shape.spacing * 1e3, geometry::memory_bytes(g.vessel) / 1048576.0);
  std::printf("inner volume: %.4f L from the grid, %.4f L closed form (%+.3f %%)\n", (vessel - taken) * 1e3,
              g.closed_form_volume * 1e3, 100.0 * ((vessel - taken) / g.closed_form_volume - 1.0));
  geometry::write_zero_surface_vtk(g.vessel, dir + "/vessel_surface.vtk");
  if (!fixed_planes.empty())
    std::printf("end plates: %zu plane walls fixed in the lab frame, at x = %.4g and %.4g m; the vessel grid is open "
                "there (its surface and slices show no ends)\n",
                fixed_planes.size(), fixed_planes.front().point.x(), fixed_planes.back().point.x());
  std::string title = "tumble geometry: " + c.path;
  for (const std::string& o : geometry_options.overrides) title += (title.find(" with ") == std::string::npos ? " with " : ", ") + o;
  std::string unlabelled;
  const auto slice = [&](const geometry::SdfGrid& grid, const char* grid_name, int axis, double pos,
                         const std::string& file, int pixels_per_cell) {
    const std::string why = write_labelled_slice(grid, grid_name, axis, pos, pixels_per_cell, title, dir + "/" + file);
    if (!why.empty() && unlabelled.empty()) unlabelled = why;
  };
  const char* names[3] = {"x", "y", "z"};
  const double centre_z = c.blender->axis_z();
  for (int a = 0; a < 3; ++a) slice(g.vessel, "vessel", a, a == 2 ? centre_z : 0.0, std::string("vessel_slice_") + names[a] + ".png", 2);
  if (g.has_baffle) {
    std::printf("baffle: %.2f cm3 of material from the grid\n", baffle * 1e6);
    geometry::write_zero_surface_vtk(g.baffle, dir + "/baffle_surface.vtk");
    slice(g.baffle, "baffle", 0, 0.0, "baffle_slice_x.png", 4);
  }
  for (std::size_t k = 0; k < g.bodies.size(); ++k) {
    const config::MeshBodyConfig& body = c.blender->bodies[k];
    std::printf("%s: %.2f cm3 of material from the grid, %.2f cm3 enclosed by its mesh (%s)\n", body.name.c_str(),
                geometry::solid_volume(g.bodies[k]) * 1e6, std::fabs(body.mesh.report.signed_volume) * 1e6,
                body.rotating ? "turns with the vessel" : "fixed in the lab frame");
    geometry::write_zero_surface_vtk(g.bodies[k], dir + "/" + surface_file_stem(body.name) + "_surface.vtk");
  }
  if (!unlabelled.empty()) std::printf("note: slices drawn without their labels (%s)\n", unlabelled.c_str());
  // The exact surfaces (what the snapshots show turning), as binary STL.
  const std::vector<BodySurface> surfaces = body_surfaces(*c.blender);
  geometry::SurfaceMesh plates;  // the fixed end plates, which close the vessel's open surface
  for (const BodySurface& s : surfaces)
    if (s.on_axis) plates = s.mesh;
  for (const BodySurface& s : surfaces) {
    const std::string file = dir + "/" + surface_file_stem(s.name) + ".stl";
    const auto bytes = geometry::write_binary_stl(
        s.mesh, s.name + " of " + c.path + (s.rotating ? " (body frame, m)" : " (lab frame, m)"), file);
    std::printf("%s surface: %zu triangles, %.1f kB binary STL (%s)", s.name.c_str(), s.mesh.triangles.size(),
                bytes / 1000.0, file.c_str());
    // The vessel's and a body's mesh are closed surfaces; the baffle's pieces overlap
    // where the blades enter the shaft, so their sum is not its volume.
    // With fixed end plates the vessel's surface is an open tube: the two
    // together enclose the free volume, the plates alone nothing.
    if (s.name == "vessel" && !plates.triangles.empty())
      std::printf(", open at its ends; with the end plates enclosing %.4f L",
                  std::fabs(geometry::enclosed_volume(s.mesh) + geometry::enclosed_volume(plates)) * 1e3);
    else if (s.name != "baffle" && !s.on_axis)
      std::printf(", enclosing %.4f L", std::fabs(geometry::enclosed_volume(s.mesh)) * 1e3);
    std::printf("\n");
  }
  std::printf("surfaces and slices written to %s/\n", dir.c_str());
  return 0;
}
}  // namespace

Command register_geometry(CLI::App& app) {
  auto* cmd = app.add_subcommand("geometry", "build the vessel grid of a blender case, print its volume, write surfaces");
  cmd->add_option("case", geometry_options.case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", geometry_options.overrides, "override a case value");
  cmd->add_option("--out", geometry_options.out_dir, "directory for the surface and slice files (must be new or empty)");
  cmd->add_flag("--overwrite", geometry_options.overwrite, "replace the files of an earlier tumble geometry in --out");
  return {cmd, [](const CommonOptions&) { return run_geometry(); }};
}

}  // namespace tumble::app
