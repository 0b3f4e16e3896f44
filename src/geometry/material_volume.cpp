// geometry/material_volume: the free volume the solids in a vessel take
// together (material_volume.hpp).
#include "geometry/material_volume.hpp"

#include <algorithm>
#include <cmath>

namespace tumble::geometry {
namespace {

// Node indices of `vessel` along axis a that lie in the node box of `g`.
void node_range(const GridShape& vessel, const GridShape& g, int a, int& first, int& last) {
  const double h = vessel.spacing;
  const double lo = (g.origin[a] - vessel.origin[a]) / h, hi = lo + g.spacing * (g.n[a] - 1) / h;
  first = std::max(0, static_cast<int>(std::ceil(std::max(lo, -1.0))));
  last = std::min(vessel.n[a] - 1, static_cast<int>(std::floor(std::min(hi, static_cast<double>(vessel.n[a])))));
}

}  // namespace

double volume_taken(const SdfGrid& vessel, const std::vector<const SdfGrid*>& solids) {
  const GridShape& s = vessel.shape;
  int lo[3] = {s.n[0], s.n[1], s.n[2]}, hi[3] = {-1, -1, -1};
  for (const SdfGrid* g : solids)
    for (int a = 0; a < 3; ++a) {
      int first = 0, last = -1;
      node_range(s, g->shape, a, first, last);
      lo[a] = std::min(lo[a], first);
      hi[a] = std::max(hi[a], last);
    }
  if (solids.empty() || hi[0] < lo[0] || hi[1] < lo[1] || hi[2] < lo[2]) return 0.0;
  const double h = s.spacing, inv_h = 1.0 / h;
  double total = 0.0;
#pragma omp parallel for reduction(+ : total) schedule(dynamic, 1)
  for (int k = lo[2]; k <= hi[2]; ++k) {
    double plane = 0.0;
    for (int j = lo[1]; j <= hi[1]; ++j) {
      double row = 0.0;
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const double phi_v = vessel.phi[grid_node_index(s, i, j, k)];
        if (phi_v * inv_h < -6.0) continue;  // in the walls: nothing free to take
        const Vec3 p{s.origin[0] + h * i, s.origin[1] + h * j, s.origin[2] + h * k};
        double phi = phi_v;
        for (const SdfGrid* g : solids) {
          const GridSample m = sample_grid(g->shape, g->phi.data(), static_cast<const double*>(nullptr), p);
          if (m.inside) phi = std::min(phi, m.phi);
        }
        if (phi < phi_v) row += trapezoid_weight(i, s.n[0]) * (smoothed_step(phi_v * inv_h) - smoothed_step(phi * inv_h));
      }
      plane += trapezoid_weight(j, s.n[1]) * row;
    }
    total += trapezoid_weight(k, s.n[2]) * plane;
  }
  return total * h * h * h;
}

}  // namespace tumble::geometry
