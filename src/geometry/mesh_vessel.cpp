// geometry/mesh_vessel: a user's mesh as the vessel (mesh_vessel.hpp).
#include "geometry/mesh_vessel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/grid_cache.hpp"
#include "geometry/mesh_solid.hpp"
#include "geometry/mesh_topology.hpp"

namespace tumble::geometry {
namespace {

// Node classes of the walk; `enclosed`: not material, not reached from
// outside (a cavity or a pocket, until counted).
constexpr std::uint8_t unknown = 0, material = 1, exterior = 2, cavity = 3, enclosed = 4;

// One connected set of non-material nodes unreachable from the box's faces.
struct Pocket {
  long nodes = 0;
  Eigen::Vector3d lo, hi;  // box of its nodes, m
};

// Marks every node of class `from` connected to `seed` (of class `from`)
// through 6-neighbours of that class as `mark`; returns the count and box.
Pocket fill_from(const GridShape& s, std::vector<std::uint8_t>& label, long long seed, std::uint8_t from,
                 std::uint8_t mark, std::vector<long long>& stack) {
  Pocket out;
  out.lo = Eigen::Vector3d::Constant(1e300);
  out.hi = -out.lo;
  const long long nx = s.n[0], nxy = nx * s.n[1];
  label[seed] = mark;
  stack.assign(1, seed);
  while (!stack.empty()) {
    const long long q = stack.back();
    stack.pop_back();
    const int i = static_cast<int>(q % nx), j = static_cast<int>((q / nx) % s.n[1]), k = static_cast<int>(q / nxy);
    ++out.nodes;
    const Eigen::Vector3d x(s.origin[0] + s.spacing * i, s.origin[1] + s.spacing * j, s.origin[2] + s.spacing * k);
    out.lo = out.lo.cwiseMin(x);
    out.hi = out.hi.cwiseMax(x);
    const auto visit = [&](bool ok, long long r) {
      if (ok && label[r] == from) {
        label[r] = mark;
        stack.push_back(r);
      }
    };
    visit(i > 0, q - 1);
    visit(i < s.n[0] - 1, q + 1);
    visit(j > 0, q - nx);
    visit(j < s.n[1] - 1, q + nx);
    visit(k > 0, q - nxy);
    visit(k < s.n[2] - 1, q + nxy);
  }
  return out;
}

// Squared distance transform along one line of n samples f (in place),
// with the site each value comes from (`site`, in place): the lower envelope
// of the parabolas (q - v)^2 + f(v) (Felzenszwalb and Huttenlocher 2012,
// sec. 3). f holds 0 at the sites and `far` elsewhere; v, z, d and e are
// work space of n, n + 1, n and n entries.
void distance_transform_line(double* f, long long* site, long n, long stride, std::vector<long>& v,
                             std::vector<double>& z, std::vector<double>& d, std::vector<long long>& e) {
  // z[0] = -1e300 ends the walk back: every intersection lies above it.
  long k = 0;
  v[0] = 0;
  z[0] = -1e300;
  z[1] = 1e300;
  for (long q = 1; q < n; ++q) {
    const double fq = f[q * stride] + double(q) * double(q);
    const auto meet = [&](long p) { return (fq - (f[p * stride] + double(p) * double(p))) / (2.0 * double(q - p)); };
    double sq = meet(v[k]);
    while (sq <= z[k]) sq = meet(v[--k]);
    ++k;
    v[k] = q;
    z[k] = sq;
    z[k + 1] = 1e300;
  }
  k = 0;
  for (long q = 0; q < n; ++q) {
    while (z[k + 1] < double(q)) ++k;
    const double dq = double(q - v[k]);
    d[q] = dq * dq + f[v[k] * stride];
    e[q] = site[v[k] * stride];
  }
  for (long q = 0; q < n; ++q) {
    f[q * stride] = d[q];
    site[q * stride] = e[q];
  }
}

// The nearest node with label `is` to every node, exactly (Euclidean, one
// pass along each axis): its index, and the squared distance in node units.
struct NearestSite {
  std::vector<double> squared;
  std::vector<long long> site;
};
NearestSite nearest_site(const GridShape& s, const std::vector<std::uint8_t>& label, std::uint8_t is) {
  // A finite stand-in for infinity: larger than any squared distance in a
  // 2^31-node grid, and small enough that differences of it stay finite.
  const double far = 1e20;
  NearestSite out;
  out.squared.resize(label.size());
  out.site.resize(label.size());
  for (std::size_t q = 0; q < label.size(); ++q) {
    out.squared[q] = label[q] == is ? 0.0 : far;
    out.site[q] = static_cast<long long>(q);
  }
  const long n[3] = {s.n[0], s.n[1], s.n[2]};
  const long stride[3] = {1, n[0], n[0] * n[1]};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const long lines = n[b] * n[c];
#pragma omp parallel
    {
      std::vector<long> v(n[a]);
      std::vector<double> z(n[a] + 1), d(n[a]);
      std::vector<long long> e(n[a]);
#pragma omp for schedule(static)
      for (long line = 0; line < lines; ++line) {
        const long ib = line % n[b], ic = line / n[b];
        const long start = ib * stride[b] + ic * stride[c];
        distance_transform_line(out.squared.data() + start, out.site.data() + start, n[a], stride[a], v, z, d, e);
      }
    }
  }
  return out;
}

std::string litres(double m3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g L", m3 * 1e3);
  return buf;
}

std::string point_mm(const Eigen::Vector3d& x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f, %.1f) mm", x.x() * 1e3, x.y() * 1e3, x.z() * 1e3);
  return buf;
}

}  // namespace

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return hex;
}

MeshVesselParams load_mesh_vessel(const std::string& path, const MeshPlacement& placement) {
  MeshVesselParams p;
  p.path = path;
  p.placement = placement;
  const TriangleMesh file = read_mesh_file(path);  // first: its messages say what is wrong with the file
  p.content_hash = file_content_hash(path);
  p.mesh = std::make_shared<const TriangleMesh>(placed(file, placement));
  p.report = check_mesh(*p.mesh);
  return p;
}

SolidPtr make_mesh_vessel_walls(const MeshVesselParams& p) {
  if (!p.mesh) throw InputError("geometry: mesh vessel: no mesh loaded");
  if (p.walls_inside)
    throw std::logic_error("geometry: a mesh vessel with inside = \"walls\" has no walls solid (voxelise_mesh_walls)");
  return make_complement(make_mesh_solid(*p.mesh));
}

SdfGrid voxelise_mesh_walls(const MeshVesselParams& p, const BoundingBox& region, double spacing, double margin) {
  if (!p.mesh) throw InputError("geometry: mesh vessel: no mesh loaded");
  SdfGrid g = voxelise(*make_mesh_solid(*p.mesh), region, spacing, margin);
  const GridShape& s = g.shape;
  const std::size_t count = g.phi.size();
  std::vector<std::uint8_t> label(count);
  for (std::size_t q = 0; q < count; ++q) label[q] = g.phi[q] < 0.0 ? material : unknown;
  // The exterior: from every unknown node on the box's faces.
  std::vector<long long> stack;
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const bool face = i == 0 || j == 0 || k == 0 || i == s.n[0] - 1 || j == s.n[1] - 1 || k == s.n[2] - 1;
        const long long q = grid_node_index(s, i, j, k);
        if (face && label[q] == unknown) fill_from(s, label, q, unknown, exterior, stack);
      }
  // What is left: the cavity, and pockets too small for a bead, which
  // become walls like the material round them.
  const double cell = s.spacing * s.spacing * s.spacing;
  std::vector<Pocket> cavities;
  for (std::size_t q = 0; q < count; ++q)
    if (label[q] == unknown) {
      const Pocket c = fill_from(s, label, static_cast<long long>(q), unknown, enclosed, stack);
      const bool pocket = c.nodes <= mesh_cavity_pocket_nodes;
      fill_from(s, label, static_cast<long long>(q), enclosed, pocket ? material : cavity, stack);
      if (!pocket) cavities.push_back(c);
    }
  if (cavities.empty())
    throw InputError("geometry: mesh vessel: the mesh encloses no cavity: its material is open to the outside, or "
                     "inside = \"free\" was meant");
  if (cavities.size() > 1) {
    std::string list;
    for (std::size_t c = 0; c < cavities.size(); ++c)
      list += (c ? "; " : "") + litres(cavities[c].nodes * cell) + " about " +
              point_mm(0.5 * (cavities[c].lo + cavities[c].hi));
    throw InputError("geometry: mesh vessel: the mesh encloses " + std::to_string(cavities.size()) +
                     " separate cavities (" + list + "): a vessel has one; join them or give the one meant as its own mesh");
  }
  // Outside the cavity: the distance to it through the tangent plane at the
  // nearest cavity node c, (x - c).n - phi(c), n the unit normal out of the
  // cavity there (-grad phi of the mesh's own signed distance, central
  // differences): exact beside a flat inner wall, and deep below zero at
  // the outer skin however thin the wall. It replaces d only where it is
  // more than a spacing deeper: beside the inner wall d is exact, and the
  // plane through a blended normal at the cavity's edges and corners may
  // overshoot it by a fraction of a spacing.
  const NearestSite nearest = nearest_site(s, label, cavity);
  const std::vector<double> phi_mesh = g.phi;
  const double h = s.spacing;
  const long long nx = s.n[0], nxy = nx * s.n[1];
#pragma omp parallel for schedule(static)
  for (long long q = 0; q < static_cast<long long>(count); ++q) {
    const double d = std::abs(phi_mesh[q]);
    if (label[q] == cavity) {
      g.phi[q] = d;
      continue;
    }
    const long long c = nearest.site[q];
    const int ci[3] = {static_cast<int>(c % nx), static_cast<int>((c / nx) % s.n[1]), static_cast<int>(c / nxy)};
    const int qi[3] = {static_cast<int>(q % nx), static_cast<int>((q / nx) % s.n[1]), static_cast<int>(q / nxy)};
    const long long step[3] = {1, nx, nxy};
    Eigen::Vector3d grad, offset;
    for (int a = 0; a < 3; ++a) {
      const bool lo = ci[a] > 0, hi = ci[a] < s.n[a] - 1;
      grad[a] = (phi_mesh[hi ? c + step[a] : c] - phi_mesh[lo ? c - step[a] : c]) / (h * ((lo ? 1 : 0) + (hi ? 1 : 0)));
      offset[a] = h * (qi[a] - ci[a]);
    }
    const double norm = grad.norm();
    const double through = norm > 0 ? -offset.dot(grad) / norm - phi_mesh[c] : offset.norm() - std::sqrt(3.0) * h;
    g.phi[q] = -(through > d + h ? through : d);
  }
  g.grad = node_gradients(s, g.phi);
  return g;
}

double mesh_vessel_volume(const MeshVesselParams& p) {
  if (!p.walls_inside || !p.mesh) return std::abs(p.report.signed_volume);
  // Per connected patch, its signed volume with its minority triangles
  // turned round (as make_mesh_solid does); the inner shells are those of
  // the sign opposite to the whole.
  const detail::MeshTopology top = detail::mesh_topology(*p.mesh);
  std::vector<double> six_v;
  const Eigen::Vector3d origin = p.mesh->vertices.empty() ? Eigen::Vector3d::Zero() : p.mesh->vertices[0];
  for (std::size_t t = 0; t < p.mesh->triangles.size(); ++t) {
    const auto& tri = p.mesh->triangles[t];
    const Eigen::Vector3d a = p.mesh->vertices[tri[0]] - origin, b = p.mesh->vertices[tri[1]] - origin,
                          c = p.mesh->vertices[tri[2]] - origin;
    const std::size_t patch = static_cast<std::size_t>(std::max(top.patch[t], 0));
    if (six_v.size() <= patch) six_v.resize(patch + 1, 0.0);
    six_v[patch] += (top.minority[t] ? -1.0 : 1.0) * a.dot(b.cross(c));
  }
  double total = 0, inner = 0;
  for (double v : six_v) total += v;
  for (double v : six_v)
    if (v * total < 0) inner += std::abs(v);
  return inner / 6.0;
}

BoundingBox mesh_vessel_bounds(const MeshVesselParams& p) { return p.report.bounds; }

SurfaceMesh mesh_vessel_surface(const MeshVesselParams& p) {
  SurfaceMesh m;
  if (!p.mesh) return m;
  m.vertices = p.mesh->vertices;
  // The surface's convention is counter-clockwise seen from the free side:
  // with inside = "free" an outward-facing mesh (positive signed volume) is
  // flipped.
  // With inside = "walls" the free side is outside the material: an
  // outward-facing mesh keeps its triangles, an inverted one is flipped.
  const bool flip = p.walls_inside ? p.report.signed_volume < 0 : p.report.signed_volume > 0;
  for (const auto& t : p.mesh->triangles) {
    const Eigen::Vector3d& a = m.vertices[t[0]];
    if ((m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).norm() == 0.0) continue;
    m.triangles.push_back(flip ? std::array<int, 3>{t[0], t[2], t[1]} : t);
  }
  return m;
}

}  // namespace tumble::geometry
