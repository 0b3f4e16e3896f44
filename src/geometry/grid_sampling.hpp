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

// The cell of the node box that holds p (clamped to the box), the fractions
// of p along its three edges and whether p was inside the box. Every reader
// of a grid (sample_grid here, the device's narrow band in walls/grid_band)
// goes through this and corner_weight, so that they agree bitwise.
struct GridCell {
  int i, j, k;
  double tx, ty, tz;
  bool inside;
};

TUMBLE_HD GridCell locate_cell(const GridShape& g, Vec3 p) {
  GridCell c{0, 0, 0, 0.0, 0.0, 0.0, true};
  const double inv_h = 1.0 / g.spacing;
  c.i = grid_cell((p.x - g.origin[0]) * inv_h, g.n[0], c.tx, c.inside);
  c.j = grid_cell((p.y - g.origin[1]) * inv_h, g.n[1], c.ty, c.inside);
  c.k = grid_cell((p.z - g.origin[2]) * inv_h, g.n[2], c.tz, c.inside);
  return c;
}

// Trilinear weight of corner `corner` (bit 0: +x, bit 1: +y, bit 2: +z).
TUMBLE_HD double corner_weight(const GridCell& c, int corner) {
  const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
  return (di ? c.tx : 1.0 - c.tx) * (dj ? c.ty : 1.0 - c.ty) * (dk ? c.tz : 1.0 - c.tz);
}

// False for a grid no sample can be taken from (fewer than 2 nodes on an
// axis, or a spacing that is not positive).
TUMBLE_HD bool grid_usable(const GridShape& g) {
  return g.n[0] >= 2 && g.n[1] >= 2 && g.n[2] >= 2 && g.spacing > 0.0;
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
  if (!grid_usable(g)) return s;
  const double inv_h = 1.0 / g.spacing;
  const GridCell cell = locate_cell(g, p);
  const double tx = cell.tx, ty = cell.ty, tz = cell.tz;
  s.inside = cell.inside;

  long long idx[8];
  double w[8];
  for (int c = 0; c < 8; ++c) {
    idx[c] = grid_node_index(g, cell.i + (c & 1), cell.j + ((c >> 1) & 1), cell.k + ((c >> 2) & 1));
    w[c] = corner_weight(cell, c);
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
