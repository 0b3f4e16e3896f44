#include "geometry/sdf_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace tumble::geometry {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// sum over nodes of w * H(sign * min(phi, planes) / h) * h^3.
double smoothed_heaviside_volume(const SdfGrid& g, double sign, const std::vector<FacePlane>& bounds = {}) {
  const GridShape& s = g.shape;
  const double h = s.spacing, inv_eps = 1.0 / h;
  double total = 0.0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int k = 0; k < s.n[2]; ++k) {
    double plane = 0.0;
    for (int j = 0; j < s.n[1]; ++j) {
      double row = 0.0;
      const double* line = g.phi.data() + grid_node_index(s, 0, j, k);
      for (int i = 0; i < s.n[0]; ++i) {
        double phi = line[i];
        if (!bounds.empty()) {
          const Eigen::Vector3d p(s.origin[0] + h * i, s.origin[1] + h * j, s.origin[2] + h * k);
          for (const FacePlane& f : bounds) phi = std::min(phi, (p - f.point).dot(f.normal));
        }
        row += trapezoid_weight(i, s.n[0]) * smoothed_step(sign * phi * inv_eps);
      }
      plane += trapezoid_weight(j, s.n[1]) * row;
    }
    total += trapezoid_weight(k, s.n[2]) * plane;
  }
  return total * h * h * h;
}

}  // namespace

SdfGrid voxelise(const Solid& solid, const BoundingBox& region, double spacing, double margin) {
  if (!(std::isfinite(spacing) && spacing > 0.0))
    throw InputError("geometry: grid spacing must be a positive length in metres, got " + num(spacing));
  if (!(std::isfinite(margin) && margin >= 0.0))
    throw InputError("geometry: grid margin must be >= 0 m, got " + num(margin));
  if (!(region.lo.allFinite() && region.hi.allFinite() && (region.lo.array() <= region.hi.array()).all()))
    throw InputError("geometry: grid region must be a finite box with lo <= hi");

  SdfGrid g;
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double extent = region.hi[a] - region.lo[a] + 2.0 * margin;
    const double cells = std::max(1.0, std::ceil(extent / spacing - 1e-9));
    nodes *= cells + 1.0;
    if (nodes > 2147483647.0)
      throw InputError("geometry: a grid of spacing " + num(spacing) + " m over this region needs more than 2^31 nodes (" +
                       num(nodes * 32.0 / 1073741824.0) + " GiB); increase the spacing");
    g.shape.n[a] = static_cast<int>(cells) + 1;
    // Centre the node box on the region so that symmetric shapes give
    // symmetric grids.
    g.shape.origin[a] = 0.5 * (region.lo[a] + region.hi[a]) - 0.5 * cells * spacing;
  }
  g.shape.spacing = spacing;

  const GridShape& s = g.shape;
  g.phi.resize(static_cast<std::size_t>(grid_node_count(s)));
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const Eigen::Vector3d p(s.origin[0] + spacing * i, s.origin[1] + spacing * j,
                                s.origin[2] + spacing * k);
        g.phi[grid_node_index(s, i, j, k)] = solid.distance(p);
      }
  g.grad = node_gradients(s, g.phi);
  return g;
}

std::vector<double> node_gradients(const GridShape& s, const std::vector<double>& phi) {
  std::vector<double> grad(3 * phi.size());
  const double inv_h = 1.0 / s.spacing;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const int c[3] = {i, j, k};
        const long long here = grid_node_index(s, i, j, k);
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[a] = c[a] > 0 ? c[a] - 1 : 0;
          hi[a] = c[a] < s.n[a] - 1 ? c[a] + 1 : s.n[a] - 1;
          const double d = phi[grid_node_index(s, hi[0], hi[1], hi[2])] -
                           phi[grid_node_index(s, lo[0], lo[1], lo[2])];
          grad[3 * here + a] = d * inv_h / (hi[a] - lo[a]);
        }
      }
  return grad;
}

GridSample sample(const SdfGrid& g, const Eigen::Vector3d& p) {
  return sample_grid(g.shape, g.phi.data(), g.grad.empty() ? nullptr : g.grad.data(),
                     Vec3{p.x(), p.y(), p.z()});
}

double trapezoid_weight(int i, int n) { return (i == 0 || i == n - 1) ? 0.5 : 1.0; }
// erfc(6) ~ 2e-17: beyond 6 h the step is 0 or 1 to double precision.
double smoothed_step(double x) { return x > 6.0 ? 1.0 : (x < -6.0 ? 0.0 : 0.5 * (1.0 + std::erf(x))); }

double free_volume(const SdfGrid& g) { return smoothed_heaviside_volume(g, 1.0); }
double solid_volume(const SdfGrid& g) { return smoothed_heaviside_volume(g, -1.0); }
double free_volume(const SdfGrid& g, const std::vector<FacePlane>& bounds) {
  return smoothed_heaviside_volume(g, 1.0, bounds);
}

std::size_t memory_bytes(const SdfGrid& g) {
  return (g.phi.capacity() + g.grad.capacity()) * sizeof(double);
}

}  // namespace tumble::geometry
