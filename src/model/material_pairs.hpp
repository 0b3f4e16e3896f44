// model/material_pairs: the contact constants of one pair of materials. A
// case gives them per contact class (particle-particle, particle-wall) and
// may override them for named pairs of materials ([[contact.pair]]); this
// is where the two meet. Plain host code.
#pragma once
#include <vector>

#include "laws/pair_params.hpp"

namespace tumble {

// The constants of the contacts between materials a and b (either order),
// already merged with the class defaults of each class.
struct MaterialPairContact {
  int a = -1, b = -1;
  laws::Interaction particle_particle{};
  laws::Interaction particle_wall{};
};

// The constants for particle material `a` touching material `b` (another
// particle's, or a wall's when `wall`), from the pair list or the class default.
inline laws::Interaction interaction_between(const std::vector<MaterialPairContact>& pairs,
                                             const laws::Interaction& class_default, int a, int b, bool wall) {
  for (const MaterialPairContact& p : pairs)
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return wall ? p.particle_wall : p.particle_particle;
  return class_default;
}

}  // namespace tumble
