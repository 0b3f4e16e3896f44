#include "geometry/tote_blender.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace tumble::geometry {
namespace {

void check_positive(double v, const char* key) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError(std::string("geometry: ") + key + " must be a positive length in metres, got " +
                     std::to_string(v));
}

}  // namespace

void validate(const ToteParams& p) {
  check_positive(p.bin_width, "tote.bin_width");
  check_positive(p.bin_height, "tote.bin_height");
  check_positive(p.hopper_height, "tote.hopper_height");
  check_positive(p.outlet_width, "tote.outlet_width");
  if (p.outlet_width > p.bin_width)
    throw InputError("geometry: tote.outlet_width (" + std::to_string(p.outlet_width) +
                     " m) is wider than tote.bin_width (" + std::to_string(p.bin_width) +
                     " m): the hopper must narrow downwards");
}

CavityMesh tote_cavity_mesh(const ToteParams& p) {
  validate(p);
  const double w = 0.5 * p.bin_width, a = 0.5 * p.outlet_width;
  std::vector<Eigen::Vector3d> v;
  for (const auto& [z, h] : {std::pair{p.bin_height, w}, std::pair{0.0, w},
                             std::pair{-p.hopper_height, a}}) {
    v.emplace_back(-h, -h, z);
    v.emplace_back(h, -h, z);
    v.emplace_back(h, h, z);
    v.emplace_back(-h, h, z);
  }
  // Lid, outlet, four bin walls (vertices 0-7), four hopper walls (4-11).
  // Bin and hopper together are convex: the hopper walls lean inwards below
  // the junction, so the cavity is the intersection of 10 half-spaces.
  const std::vector<std::vector<int>> faces = {
      {0, 1, 2, 3},  {8, 9, 10, 11},
      {0, 1, 5, 4},  {1, 2, 6, 5},   {2, 3, 7, 6},   {3, 0, 4, 7},
      {4, 5, 9, 8},  {5, 6, 10, 9},  {6, 7, 11, 10}, {7, 4, 8, 11}};
  return {v, faces};
}

SolidPtr make_tote_cavity(const ToteParams& p) {
  const CavityMesh m = tote_cavity_mesh(p);
  return make_convex_polyhedron(m.vertices, m.faces);
}

std::vector<FacePlane> tote_face_planes(const ToteParams& p) {
  const CavityMesh m = tote_cavity_mesh(p);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : m.vertices) centroid += v;
  centroid /= static_cast<double>(m.vertices.size());
  std::vector<FacePlane> planes;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d a = m.vertices[f[0]], b = m.vertices[f[1]], c = m.vertices[f[2]];
    Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    if (n.dot(centroid - a) < 0.0) n = -n;  // into the cavity (convex: the centroid is inside)
    planes.push_back({a, n});
  }
  return planes;
}

SolidPtr make_tote_walls(const ToteParams& p) { return make_complement(make_tote_cavity(p)); }

double tote_volume_closed_form(const ToteParams& p) {
  validate(p);
  const double a1 = p.bin_width * p.bin_width, a2 = p.outlet_width * p.outlet_width;
  return a1 * p.bin_height + p.hopper_height / 3.0 * (a1 + a2 + std::sqrt(a1 * a2));
}

BoundingBox tote_bounds(const ToteParams& p) {
  validate(p);
  const double w = 0.5 * p.bin_width;
  return {Eigen::Vector3d(-w, -w, -p.hopper_height), Eigen::Vector3d(w, w, p.bin_height)};
}

}  // namespace tumble::geometry
