// geometry/vessel: the dispatch from a vessel's kind to its shape's
// functions (vessel.hpp), and the tote with its baffle.
#include "geometry/vessel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/canonical_text.hpp"
#include "geometry/exact_surfaces.hpp"

namespace tumble::geometry {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string line(const char* key, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s=%.17g\n", key, v);
  return buf;
}

}  // namespace

std::string vessel_type(const VesselParams& v) {
  static const char* names[] = {"gallay_tote", "bohle_tote", "v_blender", "double_cone", "drum", "mesh"};
  return names[v.index()];
}

void validate(const VesselParams& v) {
  std::visit(Overloaded{[](const MeshVesselParams&) {}, [](const auto& p) { validate(p); }}, v);
}

SolidPtr make_vessel_walls(const VesselParams& v) {
  return std::visit(Overloaded{[](const ToteParams& p) { return make_tote_walls(p); },
                               [](const BohleToteParams& p) { return make_bohle_tote_walls(p); },
                               [](const VBlenderParams& p) { return make_v_blender_walls(p); },
                               [](const DoubleConeParams& p) { return make_double_cone_walls(p); },
                               [](const DrumParams& p) { return make_drum_walls(p); },
                               [](const MeshVesselParams& p) { return make_mesh_vessel_walls(p); }},
                    v);
}

SdfGrid voxelise_vessel(const VesselParams& v, double spacing) {
  const BoundingBox region = vessel_bounds(v);
  const auto* mesh = std::get_if<MeshVesselParams>(&v);
  if (mesh && mesh->walls_inside) return voxelise_mesh_walls(*mesh, region, spacing, 5 * spacing);
  return voxelise(*make_vessel_walls(v), region, spacing, 5 * spacing);
}

BoundingBox vessel_bounds(const VesselParams& v) {
  return std::visit(Overloaded{[](const ToteParams& p) { return tote_bounds(p); },
                               [](const BohleToteParams& p) { return bohle_tote_bounds(p); },
                               [](const VBlenderParams& p) { return v_blender_bounds(p); },
                               [](const DoubleConeParams& p) { return double_cone_bounds(p); },
                               [](const DrumParams& p) { return drum_bounds(p); },
                               [](const MeshVesselParams& p) { return mesh_vessel_bounds(p); }},
                    v);
}

double vessel_volume_closed_form(const VesselParams& v) {
  return std::visit(Overloaded{[](const ToteParams& p) { return tote_volume_closed_form(p); },
                               [](const BohleToteParams& p) { return bohle_tote_volume_closed_form(p); },
                               [](const VBlenderParams& p) { return v_blender_volume_closed_form(p); },
                               [](const DoubleConeParams& p) { return double_cone_volume_closed_form(p); },
                               [](const DrumParams& p) { return drum_volume_closed_form(p); },
                               [](const MeshVesselParams& p) { return mesh_vessel_volume(p); }},
                    v);
}

SurfaceMesh vessel_surface(const VesselParams& v) {
  return std::visit(Overloaded{[](const ToteParams& p) { return tote_surface(p); },
                               [](const BohleToteParams& p) { return bohle_tote_surface(p); },
                               [](const VBlenderParams& p) { return v_blender_surface(p); },
                               [](const DoubleConeParams& p) { return double_cone_surface(p); },
                               [](const DrumParams& p) { return drum_surface(p); },
                               [](const MeshVesselParams& p) { return mesh_vessel_surface(p); }},
                    v);
}

std::string canonical_text(const VesselParams& v) {
  const std::string type = "vessel.type=" + vessel_type(v) + "\n";
  return std::visit(
      Overloaded{[](const ToteParams& p) { return canonical_text(p); },
                 [&](const BohleToteParams& p) {
                   return type + line("bohle_tote.bin_width", p.bin_width) + line("bohle_tote.bin_height", p.bin_height) +
                          line("bohle_tote.hopper_height", p.hopper_height) +
                          line("bohle_tote.hopper_diameter", p.hopper_diameter) +
                          line("bohle_tote.outlet_diameter", p.outlet_diameter);
                 },
                 [&](const VBlenderParams& p) {
                   return type + line("v_blender.arm_radius", p.arm_radius) + line("v_blender.arm_length", p.arm_length) +
                          line("v_blender.angle_deg", p.angle_deg);
                 },
                 [&](const DoubleConeParams& p) {
                   return type + line("double_cone.radius", p.radius) + line("double_cone.band_height", p.band_height) +
                          line("double_cone.cone_height", p.cone_height) + line("double_cone.end_radius", p.end_radius);
                 },
                 [&](const DrumParams& p) {
                   return type + line("drum.radius", p.radius) + line("drum.length", p.length) +
                          // "true" as before fixed plates existed, so turning drums keep their cached grids.
                          "drum.end_caps=" + (p.ends == DrumEnds::fixed ? "fixed" : "true") + "\n" +
                          "drum.lifters=" + std::to_string(p.lifters) + "\n" + line("drum.lifter_height", p.lifter_height) +
                          line("drum.lifter_width", p.lifter_width);
                 },
                 [&](const MeshVesselParams& p) {
                   // The content, not the path: an edited file gets a new grid, a
                   // moved one keeps its grid.
                   const Eigen::Vector3d& r = p.placement.rotation_deg;
                   const Eigen::Vector3d& t = p.placement.translation;
                   return type + "mesh.content_fnv1a64=" + p.content_hash + "\n" + line("mesh.scale", p.placement.scale) +
                          line("mesh.rx", r.x()) + line("mesh.ry", r.y()) + line("mesh.rz", r.z()) + line("mesh.tx", t.x()) +
                          line("mesh.ty", t.y()) + line("mesh.tz", t.z()) +
                          (p.walls_inside ? "mesh.inside=walls\n" : "");  // absent for "free", as before it existed
                 }},
      v);
}

VesselAxis default_axis(const VesselParams& v) {
  return std::visit(Overloaded{// The totes: horizontal through the bin's centre at mid-height, turned
                               // 30 degrees from the bin wall (SPEC.md section 2, assumed).
                               [](const ToteParams& p) { return VesselAxis{30.0, 0.5 * p.bin_height}; },
                               [](const BohleToteParams& p) { return VesselAxis{30.0, 0.5 * p.bin_height}; },
                               // Through both arms, in the V's plane.
                               [](const VBlenderParams& p) { return VesselAxis{0.0, v_blender_axis_height(p)}; },
                               // Through the band, perpendicular to the cones' axis.
                               [](const DoubleConeParams&) { return VesselAxis{0.0, 0.0}; },
                               // The drum's own axis.
                               [](const DrumParams&) { return VesselAxis{0.0, 0.0}; },
                               // A CAD vessel: the body x axis through the middle of its box.
                               [](const MeshVesselParams& p) {
                                 return VesselAxis{0.0, 0.5 * (p.report.bounds.lo.z() + p.report.bounds.hi.z())};
                               }},
                    v);
}

double picture_extent(const VesselParams& v, double axis_height) {
  if (const auto* t = std::get_if<ToteParams>(&v))  // as before, so the tote's pictures do not change
    return 1.25 * std::sqrt(2.0) * std::max(t->bin_width, t->bin_height + t->hopper_height);
  // Twice the farthest box corner from the axis centre (0, 0, axis_height).
  const BoundingBox b = vessel_bounds(v);
  double reach = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(),
                            ((k & 4) ? b.hi.z() : b.lo.z()) - axis_height);
    reach = std::max(reach, c.norm());
  }
  return 1.25 * 2.0 * reach;
}

std::vector<FacePlane> vessel_fixed_planes(const VesselParams& v) {
  if (const auto* d = std::get_if<DrumParams>(&v)) return drum_end_plates(*d);
  return {};
}

SurfaceMesh vessel_fixed_surface(const VesselParams& v) {
  if (const auto* d = std::get_if<DrumParams>(&v)) return drum_end_plates_surface(*d);
  return {};
}

std::optional<std::vector<FacePlane>> vessel_face_planes(const VesselParams& v) {
  if (const auto* t = std::get_if<ToteParams>(&v)) return tote_face_planes(*t);
  return std::nullopt;
}

SolidPtr make_vessel(const ToteParams& tote, const std::optional<BaffleParams>& baffle) {
  if (!baffle) return make_tote_walls(tote);
  validate_fits(*baffle, tote);
  return make_union(make_tote_walls(tote), make_baffle(*baffle));
}

BoundingBox vessel_bounds(const ToteParams& tote) { return tote_bounds(tote); }

double vessel_volume_closed_form(const ToteParams& tote, const std::optional<BaffleParams>& baffle) {
  // The shaft's end faces lie on the walls, so no baffle material is outside
  // the cavity (validate_fits guarantees it).
  if (!baffle) return tote_volume_closed_form(tote);
  validate_fits(*baffle, tote);
  return tote_volume_closed_form(tote) - baffle_volume_closed_form(*baffle);
}

}  // namespace tumble::geometry
