// geometry/exact_surfaces: the vessel and baffle as small exact triangle
// meshes (from their parameters, not from a grid), for showing them turning
// with the particles in ParaView (the snapshot series' vessel.xdmf and
// baffle.xdmf). Every triangle has a non-zero area: the tote is its 10
// faces (20 triangles), the baffle a polygonal shaft with caps and one box
// per blade. Body frame, metres.
#pragma once
#include "geometry/baffle.hpp"
#include "geometry/surface_export.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry {

// The cavity's boundary, each triangle counter-clockwise seen from inside.
SurfaceMesh tote_surface(const ToteParams& p);

// The shaft as a prism of `segments` sides (its vertices on the cylinder)
// with both end caps, and each blade as its box from the shaft axis out to
// blade_width (the part inside the shaft is hidden by it). Closed pieces,
// each counter-clockwise seen from outside; they overlap where a blade
// enters the shaft (a picture, not a solid).
SurfaceMesh baffle_surface(const BaffleParams& p, int segments = 48);

// Volume enclosed by closed, consistently oriented pieces (divergence
// theorem; positive when counter-clockwise seen from outside).
double enclosed_volume(const SurfaceMesh& m);

}  // namespace tumble::geometry
