// tests/support/bed: a box of plane walls with particles on a jittered
// lattice above its floor, to be poured (settled under gravity).
#pragma once
#include <random>

#include "support/scenarios.hpp"

namespace tumble::test {

struct BoxBed {
  double width;  // inner size in x and y, m
  Model model;
};

inline BoxBed poured_box(int count, double diameter, double width, unsigned seed, Accumulation mode) {
  const laws::Material glass = soft_glass();
  BoxBed bed{width, {}};
  Model& m = bed.model;
  m.accumulation = mode;
  m.particle_materials = {glass};
  m.wall_materials = {glass};
  m.particle_particle = with_restitution(0.5, 0.3, 0.01);
  m.particle_wall = m.particle_particle;
  m.dt = 2e-5;
  m.skin = 0.1 * diameter;
  const double h = 0.5 * width;
  m.walls = {plane({0, 0, 0}, {0, 0, 1}, "floor"), plane({-h, 0, 0}, {1, 0, 0}, "x-"), plane({h, 0, 0}, {-1, 0, 0}, "x+"),
             plane({0, -h, 0}, {0, 1, 0}, "y-"), plane({0, h, 0}, {0, -1, 0}, "y+")};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05 * diameter, 0.05 * diameter);
  std::uniform_real_distribution<double> size(0.95, 1.05);  // +-5 % polydisperse
  const double pitch = 1.15 * diameter;
  const int per_row = static_cast<int>((width - diameter) / pitch);
  for (int i = 0; i < count; ++i) {
    const int ix = i % per_row, iy = (i / per_row) % per_row, iz = i / (per_row * per_row);
    const Vec3 x{-h + 0.6 * diameter + ix * pitch + jitter(rng), -h + 0.6 * diameter + iy * pitch + jitter(rng),
                 0.6 * diameter + iz * pitch};
    m.particles.push_back(sphere(x, {0, 0, -0.1}, 0.5 * diameter * size(rng)));
  }
  return bed;
}

}  // namespace tumble::test
