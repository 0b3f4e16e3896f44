// geometry/grid_sampling: reading a signed-distance grid at a point. Header
// only, plain C++ on tumble::Vec3 with TUMBLE_HD on every function, so the
// same code runs in the host tests and in device wall-contact kernels. No
// allocation, no exceptions, and no NaN or inf for any finite query point.
#pragma once
#include "core/host_device.hpp"
#include "core/vec3.hpp"

namespace tumble::geometry {

// Node (i, j, k) sits at origin + spacing * (i, j, k); node values are stored
// at linear index i + n[0] * (j + n[1] * k). n[a] >= 2 on every axis.
struct GridShape {
  double origin[3];
  double spacing;
  int n[3];
};

struct GridSample {
  double phi;        // interpolated signed distance (m)
  Vec3 gradient;     // interpolated grad phi, about unit length; not normalised
  bool inside;       // p lies in the node box; if false, phi and gradient are
                     // those of the nearest point of the box (finite)
};

TUMBLE_HD long long grid_node_index(const GridShape& g, int i, int j, int k) {
  return i + static_cast<long long>(g.n[0]) * (j + static_cast<long long>(g.n[1]) * k);
}

TUMBLE_HD long long grid_node_count(const GridShape& g) {
  return static_cast<long long>(g.n[0]) * g.n[1] * g.n[2];
}

// Cell index and fraction along one axis; clamps to the node box, written so
// that a NaN or huge coordinate never reaches the float-to-int conversion.
TUMBLE_HD int grid_cell(double u, int n, double& t, bool& inside) {
  if (!(u >= 0.0)) { u = 0.0; inside = false; }
  if (u > n - 1.0) { u = n - 1.0; inside = false; }
  int i = static_cast<int>(u);
  if (i > n - 2) i = n - 2;
  t = u - i;
  return i;
}

// The block of cells (block_cells cells per axis, `blocks` blocks per axis)
// holding the cell that sample_grid interpolates in at p, or -1 when p is
// outside the node box. Same cell arithmetic as sample_grid.
TUMBLE_HD long long grid_block_of(const GridShape& g, int block_cells, const int blocks[3], Vec3 p) {
  if (g.n[0] < 2 || g.n[1] < 2 || g.n[2] < 2 || !(g.spacing > 0.0) || block_cells < 1) return -1;
  const double inv_h = 1.0 / g.spacing;
  bool inside = true;
  double t;
  const int i = grid_cell((p.x - g.origin[0]) * inv_h, g.n[0], t, inside) / block_cells;
  const int j = grid_cell((p.y - g.origin[1]) * inv_h, g.n[1], t, inside) / block_cells;
  const int k = grid_cell((p.z - g.origin[2]) * inv_h, g.n[2], t, inside) / block_cells;
  if (!inside) return -1;
  return i + static_cast<long long>(blocks[0]) * (j + static_cast<long long>(blocks[1]) * k);
}

// Trilinear interpolation of phi. With grad (3 values per node, xyz
// interleaved) the node gradients are interpolated the same way; without it
// the gradient is the exact gradient of the trilinear interpolant, which is
// discontinuous across cell faces.
// Node values may be stored as double (host geometry) or float (the device
// copies of walls/walls.hpp); the interpolation is always in double.
template <class T>
TUMBLE_HD GridSample sample_grid(const GridShape& g, const T* phi, const T* grad, Vec3 p) {
  GridSample s{0.0, {0.0, 0.0, 0.0}, false};
  if (g.n[0] < 2 || g.n[1] < 2 || g.n[2] < 2 || !(g.spacing > 0.0)) return s;
  const double inv_h = 1.0 / g.spacing;
  bool inside = true;
  double tx, ty, tz;
  const int i = grid_cell((p.x - g.origin[0]) * inv_h, g.n[0], tx, inside);
  const int j = grid_cell((p.y - g.origin[1]) * inv_h, g.n[1], ty, inside);
  const int k = grid_cell((p.z - g.origin[2]) * inv_h, g.n[2], tz, inside);
  s.inside = inside;

  long long idx[8];
  double w[8];
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    idx[c] = grid_node_index(g, i + di, j + dj, k + dk);
    w[c] = (di ? tx : 1.0 - tx) * (dj ? ty : 1.0 - ty) * (dk ? tz : 1.0 - tz);
  }
  for (int c = 0; c < 8; ++c) s.phi += w[c] * phi[idx[c]];

  if (grad) {
    for (int c = 0; c < 8; ++c) {
      s.gradient.x += w[c] * grad[3 * idx[c] + 0];
      s.gradient.y += w[c] * grad[3 * idx[c] + 1];
      s.gradient.z += w[c] * grad[3 * idx[c] + 2];
    }
  } else {
    // d/dt of the trilinear form, one axis at a time: differences of the
    // corner values along that axis, weighted by the other two fractions.
    double d[3] = {0.0, 0.0, 0.0};
    for (int c = 0; c < 8; ++c) {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double v = phi[idx[c]];
      const double wx = di ? tx : 1.0 - tx, wy = dj ? ty : 1.0 - ty, wz = dk ? tz : 1.0 - tz;
      d[0] += (di ? v : -v) * wy * wz;
      d[1] += (dj ? v : -v) * wx * wz;
      d[2] += (dk ? v : -v) * wx * wy;
    }
    s.gradient = Vec3{d[0] * inv_h, d[1] * inv_h, d[2] * inv_h};
  }
  return s;
}

}  // namespace tumble::geometry
