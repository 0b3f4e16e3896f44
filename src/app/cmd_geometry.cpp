// app/cmd_geometry: `tumble geometry CASE` builds (or loads from the cache)
// the vessel and baffle grids of a blender case, prints the inner volume
// against the closed form and writes the zero surfaces (VTK, for ParaView)
// and slice pictures, so a user can see what the particles will see. A
// folder that already holds files is refused unless --overwrite.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/blender_setup.hpp"
#include "app/commands.hpp"
#include "app/run_directory.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::app {
namespace {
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
  const double vessel = geometry::free_volume(g.vessel);
  const double baffle = g.has_baffle ? geometry::solid_volume(g.baffle) : 0.0;
  std::printf("vessel grid: %d x %d x %d nodes, spacing %.4g mm, %.1f MiB\n", g.vessel.shape.n[0], g.vessel.shape.n[1],
              g.vessel.shape.n[2], g.vessel.shape.spacing * 1e3, geometry::memory_bytes(g.vessel) / 1048576.0);
  std::printf("inner volume: %.4f L from the grid, %.4f L closed form (%+.3f %%)\n", (vessel - baffle) * 1e3,
              g.closed_form_volume * 1e3, 100.0 * ((vessel - baffle) / g.closed_form_volume - 1.0));
  geometry::write_zero_surface_vtk(g.vessel, dir + "/vessel_surface.vtk");
  const int axes[3] = {0, 1, 2};
  const char* names[3] = {"x", "y", "z"};
  const double centre_z = c.blender->axis_height ? *c.blender->axis_height : 0.5 * c.blender->tote.bin_height;
  for (int a : axes) {
    const double pos = a == 2 ? centre_z : 0.0;
    geometry::write_slice_png(g.vessel, a, pos, dir + "/vessel_slice_" + names[a] + ".png", 2);
  }
  if (g.has_baffle) {
    std::printf("baffle: %.2f cm3 of material from the grid\n", baffle * 1e6);
    geometry::write_zero_surface_vtk(g.baffle, dir + "/baffle_surface.vtk");
    geometry::write_slice_png(g.baffle, 0, 0.0, dir + "/baffle_slice_x.png", 4);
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
