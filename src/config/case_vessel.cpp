// [vessel]: which vessel a blender case turns and its dimensions
// (docs/case-format.md). A case without [vessel] is the Gallay tote, whose
// four dimensions may stand in [blender] as they did before [vessel]
// existed; the geometry validators have the last word, re-worded with the
// key's location. A mesh vessel's file is read here, relative to the case
// file, and checked against the grid spacing once that is known.
#include <filesystem>

#include "config/case_sections.hpp"
#include "core/error.hpp"
#include "geometry/mesh_vessel.hpp"

namespace tumble::config::detail {
namespace {

const std::vector<std::string> kTypes = {"gallay_tote", "bohle_tote", "v_blender", "double_cone", "drum", "mesh"};
const char* const kToteKeys[] = {"bin_width", "bin_height", "hopper_height", "outlet_width"};

// The Gallay tote, each key from [vessel] or [blender] (not both).
geometry::ToteParams read_gallay(const Section& b, const std::optional<Section>& v) {
  geometry::ToteParams t;
  double* fields[] = {&t.bin_width, &t.bin_height, &t.hopper_height, &t.outlet_width};
  const Section* where_outlet = &b;
  for (int k = 0; k < 4; ++k) {
    const char* key = kToteKeys[k];
    if (v && v->has(key) && b.has(key))
      v->fail(key, "also given in [blender] (" + b.location_of(key) + "): give the tote's dimensions in one place");
    const Section& s = v && v->has(key) ? *v : b;
    *fields[k] = s.number(key, *fields[k], Range::above(0));
    if (k == 3) where_outlet = &s;
  }
  if (t.outlet_width > t.bin_width)
    where_outlet->fail("outlet_width", "must be <= bin_width (" + format_number(t.bin_width) + " m): the hopper narrows downwards");
  checked_by_geometry(v ? *v : b, [&] { geometry::validate(t); });
  return t;
}

geometry::BohleToteParams read_bohle(const Section& v) {
  geometry::BohleToteParams p;
  p.bin_width = v.number("bin_width", p.bin_width, Range::above(0));
  p.bin_height = v.number("bin_height", p.bin_height, Range::above(0));
  p.hopper_height = v.number("hopper_height", p.hopper_height, Range::above(0));
  p.hopper_diameter = v.number("hopper_diameter", p.bin_width, Range::above(0));
  p.outlet_diameter = v.number("outlet_diameter", p.outlet_diameter, Range::at_least(0));
  if (p.hopper_diameter > p.bin_width)
    v.fail("hopper_diameter", "must be <= bin_width (" + format_number(p.bin_width) + " m): the cone starts inside the bin's floor");
  if (p.outlet_diameter >= p.hopper_diameter)
    v.fail("outlet_diameter", "must be < hopper_diameter (" + format_number(p.hopper_diameter) + " m): the hopper narrows downwards");
  checked_by_geometry(v, [&] { geometry::validate(p); });
  return p;
}

geometry::VBlenderParams read_v_blender(const Section& v) {
  geometry::VBlenderParams p;
  p.arm_radius = v.number("arm_radius", p.arm_radius, Range::above(0));
  p.arm_length = v.number("arm_length", p.arm_length, Range::above(0));
  p.angle_deg = v.number("angle_deg", p.angle_deg, Range::closed(10, 170));
  try {
    geometry::validate(p);
  } catch (const InputError& e) {
    v.fail("arm_length", std::string(e.what()).substr(std::string("geometry: v_blender.arm_length ").size()));
  }
  return p;
}

geometry::DoubleConeParams read_double_cone(const Section& v) {
  geometry::DoubleConeParams p;
  p.radius = v.number("radius", p.radius, Range::above(0));
  p.band_height = v.number("band_height", p.band_height, Range::at_least(0));
  p.cone_height = v.number("cone_height", p.cone_height, Range::above(0));
  p.end_radius = v.number("end_radius", p.end_radius, Range::at_least(0));
  if (p.end_radius >= p.radius)
    v.fail("end_radius", "must be < radius (" + format_number(p.radius) + " m): the cones narrow towards the ends");
  checked_by_geometry(v, [&] { geometry::validate(p); });
  return p;
}

geometry::DrumParams read_drum(const Section& v) {
  geometry::DrumParams p;
  p.radius = v.number("radius", p.radius, Range::above(0));
  p.length = v.number("length", p.length, Range::above(0));
  // true / "turning": caps turning with the drum; "fixed": plates at rest in
  // the lab frame. false / "open" is refused: nothing would keep the beads in.
  const toml::node* ends = v.has("end_caps") ? v.table().get("end_caps") : nullptr;
  const std::string open_drum = "an open drum is not supported (its beads would run out of the ends; discharge is not "
                                "modelled): give end_caps = \"fixed\" for end plates that stay still while the drum "
                                "turns, or true (\"turning\") for caps turning with it";
  if (ends && ends->is_boolean()) {
    if (!v.boolean("end_caps", true)) v.fail("end_caps", open_drum);
  } else {
    const std::string kind = v.choice("end_caps", "turning", {"turning", "fixed", "open"});
    if (kind == "open") v.fail("end_caps", open_drum);
    if (kind == "fixed") p.ends = geometry::DrumEnds::fixed;
  }
  p.lifters = static_cast<int>(v.integer("lifters", p.lifters, 0, 64));
  p.lifter_height = v.number("lifter_height", p.lifter_height, Range::open(0, p.radius));
  p.lifter_width = v.number("lifter_width", p.lifter_width, Range::open(0, 2 * p.radius));
  try {
    geometry::validate(p);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    v.fail(msg.find("lifter_height") != std::string::npos ? "lifter_height" : "lifter_width",
           msg.substr(msg.find(' ', msg.find("drum.")) + 1));
  }
  return p;
}

geometry::MeshVesselParams read_mesh(const Section& v, CaseConfig& c) {
  // "walls": the mesh is the vessel's material (a body with wall thickness)
  // and the cavity it encloses is free; the grid finds the cavity, and its
  // errors (none, or several) name this key.
  const std::string inside = v.choice("inside", "free", {"free", "walls"});
  geometry::MeshVesselParams m = read_placed_mesh(v, c);
  m.walls_inside = inside == "walls";
  c.sources.where["vessel.inside"] = v.where("inside");
  return m;
}

}  // namespace

geometry::MeshVesselParams read_placed_mesh(const Section& v, const CaseConfig& c) {
  const std::string file = v.required_string("mesh");
  if (file.empty()) v.fail("mesh", "must name a mesh file (STL or OBJ)");
  geometry::MeshPlacement placement;
  placement.scale = v.number("scale", placement.scale, Range::above(0));
  const Vec3 r = v.vec3("rotation_deg", Vec3{0, 0, 0}), t = v.vec3("translation", Vec3{0, 0, 0});
  placement.rotation_deg = Eigen::Vector3d(r.x, r.y, r.z);
  placement.translation = Eigen::Vector3d(t.x, t.y, t.z);
  namespace fs = std::filesystem;
  fs::path path(file);
  if (path.is_relative()) path = fs::path(c.resource_dir) / path;
  try {
    return geometry::load_mesh_vessel(path.lexically_normal().string(), placement);
  } catch (const InputError& e) {
    v.fail("mesh", e.what());
  }
}

void read_vessel(const Section& root, const Section& b, BlenderConfig& bc, CaseConfig& c) {
  const std::optional<Section> v = root.table("vessel");
  std::string type = "gallay_tote";
  if (v) {
    if (!v->has("type")) {
      v->blame_near_miss("type");
      v->fail("missing key 'type': one of gallay_tote, bohle_tote, v_blender, double_cone, drum, mesh");
    }
    type = v->choice("type", type, kTypes);
  }
  if (type != "gallay_tote")
    for (const char* key : kToteKeys)
      if (b.has(key))
        b.fail(key, "is the Gallay tote's, but the vessel is [vessel] type = \"" + type +
                        "\": give that vessel's dimensions in [vessel] (docs/case-format.md)");
  if (type == "gallay_tote") bc.vessel = read_gallay(b, v);
  else if (type == "bohle_tote") bc.vessel = read_bohle(*v);
  else if (type == "v_blender") bc.vessel = read_v_blender(*v);
  else if (type == "double_cone") bc.vessel = read_double_cone(*v);
  else if (type == "drum") bc.vessel = read_drum(*v);
  else bc.vessel = read_mesh(*v, c);
  if (v) c.sources.where["vessel"] = v->where("type");
}

void check_vessel_mesh(const Section& root, const BlenderConfig& bc, double h, CaseConfig& c) {
  const auto* m = std::get_if<geometry::MeshVesselParams>(&bc.vessel);
  if (!m) return;
  const std::optional<Section> v = root.table("vessel");
  std::vector<std::string> warnings;
  geometry::require_usable(m->report, h, v->where("mesh"), warnings);
  for (std::string& w : warnings) c.warnings.push_back(std::move(w));
}

}  // namespace tumble::config::detail
