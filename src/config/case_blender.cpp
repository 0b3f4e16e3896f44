// [blender], [baffle], [grid], [fill], [analysis]: a tote-blender case
// (SPEC.md sections 2-4). Vessel and baffle defaults are the geometry
// module's (the assumed 14-litre tote and the study's five-bladed baffle);
// the geometry validators have the last word, their messages prefixed with
// the table they concern.
#include <cmath>
#include <limits>

#include "config/case_sections.hpp"
#include "core/error.hpp"

namespace tumble::config::detail {
namespace {

// The rotation and the walls' material; the vessel itself is read_vessel's.
void read_drive(const Section& b, BlenderConfig& bc, const CaseConfig& c) {
  const geometry::BoundingBox box = geometry::vessel_bounds(bc.vessel);
  bc.axis_offset_deg = b.number("axis_offset_deg", geometry::default_axis(bc.vessel).offset_deg, Range::closed(-180, 180));
  bc.axis_height = b.optional_number("axis_height", Range::open(box.lo.z(), box.hi.z()));
  // Fixed end plates stay perpendicular to the axis only if the drum turns
  // about its own axis; turned about another, the shell would sweep through them.
  const auto* drum = std::get_if<geometry::DrumParams>(&bc.vessel);
  if (drum && drum->ends == geometry::DrumEnds::fixed) {
    const char* why = "a drum with end_caps = \"fixed\" must turn about its own axis (body x through z = 0): its end "
                      "plates stay still in the lab frame, perpendicular to that axis";
    if (std::fmod(std::abs(bc.axis_offset_deg), 180.0) != 0.0) b.fail("axis_offset_deg", std::string(why) + "; give 0");
    if (bc.axis_height && *bc.axis_height != 0.0) b.fail("axis_height", std::string(why) + "; give 0 or leave it out");
  }
  bc.rpm = b.number("rpm", bc.rpm, Range::above(0));
  bc.ramp_time = b.number("ramp_time", bc.ramp_time, Range::at_least(0));
  bc.revolutions = b.number("revolutions", bc.revolutions, Range::above(0));
  bc.wall_material = b.required_string("wall_material");
  bc.wall_material_index = resolve_material(b, "wall_material", c);
  bc.vessel_walls = b.choice("vessel_walls", bc.vessel_walls, {"grid", "planes"});
  if (bc.vessel_walls == "planes" && !geometry::vessel_face_planes(bc.vessel))
    b.fail("vessel_walls", "\"planes\" needs a vessel made of flat faces: only the Gallay tote has its exact face planes; "
                           "[vessel] type = \"" + geometry::vessel_type(bc.vessel) + "\" takes \"grid\"");
}

void read_baffle(const Section& root, BlenderConfig& bc, const Section& blender) {
  geometry::BaffleParams& p = bc.baffle;
  // The baffle is designed for the Gallay tote: another vessel has none
  // unless asked, and asking is refused below. Its keys are still read
  // against the default tote, so a typo is found.
  const geometry::ToteParams tote = bc.tote() ? *bc.tote() : geometry::ToteParams{};
  p = geometry::default_baffle_for(tote);
  bc.baffle_enabled = bc.tote() != nullptr;
  const auto s = root.table("baffle");
  if (s) {
    bc.baffle_enabled = s->boolean("enabled", true);
    if (bc.baffle_enabled && !bc.tote())
      s->fail("enabled", "the baffle is designed for the Gallay tote and has no fit check for [vessel] type = \"" +
                             geometry::vessel_type(bc.vessel) + "\": set enabled = false or remove [baffle]");
    p.n_blades = static_cast<int>(s->integer("blades", p.n_blades, 1, 64));
    p.blade_width = s->number("blade_width", p.blade_width, Range::above(0));
    p.blade_thickness = s->number("blade_thickness", p.blade_thickness, Range::above(0));
    p.blade_length = s->number("blade_length", p.blade_length, Range::above(0));
    p.blade_offset = s->number("blade_offset", p.blade_offset);
    p.shaft_diameter = s->number("shaft_diameter", p.shaft_diameter, Range::above(0));
    p.shaft_centre.z() = s->number("shaft_height", p.shaft_centre.z(),
                                   Range::open(-tote.hopper_height, tote.bin_height));
    p.phase_deg = s->number("phase_deg", p.phase_deg);
    bc.baffle_walls = s->choice("walls", bc.baffle_walls, {"grid", "solids"});
  }
  // A disabled baffle's keys are still read (and range-checked) so that
  // switching it on later cannot reveal a typo.
  if (bc.baffle_enabled) checked_by_geometry(s ? *s : blender, [&] { geometry::validate_fits(p, tote); });
}

void read_fill(const Section& root, BlenderConfig& bc, CaseConfig& c) {
  const auto f = root.table("fill");
  if (!f) {
    root.blame_near_miss("fill");
    throw InputError(root.location_of("blender") +
                     ": a [blender] case needs a [fill] table (count or fill_fraction, particle_material)");
  }
  if (const auto n = f->optional_integer("count", 1, 1000000000)) bc.count = static_cast<long>(*n);
  bc.fill_fraction = f->optional_number("fill_fraction", Range::open(0, 1));
  if (bc.count && bc.fill_fraction)
    f->fail("fill_fraction", "give either count or fill_fraction, not both");
  if (!bc.count && !bc.fill_fraction) {
    f->blame_near_miss("count");
    f->blame_near_miss("fill_fraction");
    f->fail("missing key 'count' (number of particles) or 'fill_fraction' (of the vessel volume, in (0, 1))");
  }
  // The filling is checked against the vessel later (make_blender_world).
  c.sources.where["fill.count"] = f->where(bc.count ? "count" : "fill_fraction");
  bc.bed_solid_fraction = f->number("bed_solid_fraction", bc.bed_solid_fraction, Range::open(0, 0.74));
  bc.diameter = f->number("diameter", bc.diameter, Range::above(0));
  bc.polydispersity = f->number("polydispersity", bc.polydispersity, Range::half_open(0, 0.5));
  bc.particle_material = f->required_string("particle_material");
  bc.particle_material_index = resolve_particle_material(*f, "particle_material", c);
  bc.loading = f->choice("loading", bc.loading, {"axial", "top-bottom", "front-back", "random"});
  bc.seed = static_cast<unsigned>(f->integer("seed", bc.seed, 0, std::numeric_limits<unsigned>::max()));
  bc.settle_time = f->number("settle_time", bc.settle_time, Range::at_least(0));
  bc.settle_energy = f->number("settle_energy", bc.settle_energy, Range::above(0));
}

void read_analysis(const Section& root, BlenderConfig& bc) {
  bc.pictures_at = {0.0, 0.5 * bc.revolutions, bc.revolutions};
  const auto a = root.table("analysis");
  if (!a) return;
  bc.analysis_interval = a->number("interval", bc.analysis_interval, Range::above(0));
  bc.cell_size = a->number("cell_size", bc.cell_size, Range::at_least(0));
  bc.min_particles = static_cast<int>(a->integer("min_particles", bc.min_particles, 1, 1000000000));
  // Revolutions past the end are allowed (a shorter run of a case needs one
  // override): they are skipped with a note (app/blender_setup).
  if (auto at = a->numbers("pictures_at", Range::at_least(0))) bc.pictures_at = std::move(*at);
}

}  // namespace

void read_blender(const Section& root, CaseConfig& c) {
  const std::optional<Section> b = root.table("blender");
  BlenderConfig bc;
  bc.grid_cache = default_grid_cache_dir();
  read_vessel(root, *b, bc, c);
  read_drive(*b, bc, c);
  read_baffle(root, bc, *b);
  if (const auto g = root.table("grid")) {
    bc.grid_spacing = g->number("spacing", bc.grid_spacing, Range::at_least(0));
    if (bc.grid_spacing > 0) c.sources.where["grid.spacing"] = g->where("spacing");
    bc.grid_cache = g->string("cache_dir", bc.grid_cache);
  }
  read_fill(root, bc, c);
  {
    // The grid spacing a run will use (app/blender_setup: half the smallest radius by default).
    const double h = bc.grid_spacing > 0 ? bc.grid_spacing : 0.25 * bc.diameter * (1.0 - bc.polydispersity);
    check_vessel_mesh(root, bc, h, c);
    read_mesh_bodies(root, bc, h, c);
  }
  read_analysis(root, bc);
  c.blender = std::move(bc);
}

}  // namespace tumble::config::detail
