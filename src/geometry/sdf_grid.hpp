// geometry/sdf_grid: a solid voxelised into node values of its signed
// distance and of its gradient, on the host, ready to copy to the device
// and read there with grid_sampling.hpp.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/bounding_box.hpp"
#include "geometry/face_plane.hpp"
#include "geometry/grid_sampling.hpp"
#include "geometry/solid.hpp"

namespace tumble::geometry {

struct SdfGrid {
  GridShape shape{};
  std::vector<double> phi;   // one per node, index as in GridShape
  std::vector<double> grad;  // three per node, xyz interleaved
  std::string key;           // cache key (hex) when it came through grid_cache
};

// Samples s at the nodes of a grid of the given spacing covering `region`
// grown by `margin` on every side (the node box is centred on it and rounded
// up to whole cells), then computes the node gradients. OpenMP over k; s
// must be thread-safe (every Solid is). Throws InputError for spacing <= 0,
// margin < 0, an inverted region or a grid of more than 2^31 nodes.
SdfGrid voxelise(const Solid& s, const BoundingBox& region, double spacing, double margin);

// Node gradients of phi: central differences, one-sided at the border. At a
// node where phi is linear over the stencil (a flat wall) they are exact.
std::vector<double> node_gradients(const GridShape& shape, const std::vector<double>& phi);

// sample_grid() on this grid with its node gradients.
GridSample sample(const SdfGrid& g, const Eigen::Vector3d& p);

// Volume of the node box where phi > 0 (free_volume) or phi < 0
// (solid_volume), from the node values alone: the trapezoidal sum of the
// smoothed Heaviside H(phi) = (1 + erf(phi / h)) / 2. Second order in h:
// the erf step is odd about phi = 0, so a flat wall is exact up to the
// lattice (aliasing) term, of relative size exp(-pi^2) ~ 5e-5 per wall cell
// layer (Poisson summation of a Gaussian of width h); curvature, edges and
// corners add c h^2 per unit length of edge (Steiner's formula for the
// parallel sets). Requires the set it measures to end, or the box edge to
// cut it straight, at least ~4 h inside the node box.
double free_volume(const SdfGrid& g);
double solid_volume(const SdfGrid& g);
// The two ingredients of those sums (also geometry/material_volume): the
// trapezoid weight of node i of n along one axis, and the smoothed
// Heaviside step H(x) = (1 + erf(x)) / 2 of x = phi / h.
double trapezoid_weight(int i, int n);
double smoothed_step(double x);

// free_volume of the part of the free set on the free side of every plane
// in `bounds` (the drum's fixed end plates, walls of their own that the
// grid leaves open): the same sum over min(phi, distance to each plane).
// The minimum is the intersection's distance, exact inside and a bound
// outside (solid.hpp), with an exact zero set, so the sum keeps its second
// order; each plane must cut the node box at least ~4 h inside its edge.
// No planes: free_volume(g), bitwise.
double free_volume(const SdfGrid& g, const std::vector<FacePlane>& bounds);

// Bytes held by the node arrays (what a device copy of them will need).
std::size_t memory_bytes(const SdfGrid& g);

}  // namespace tumble::geometry
