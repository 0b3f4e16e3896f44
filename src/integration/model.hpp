// integration/model: everything a Simulation is made from, as plain host
// data. The case reader (config/) and the blender set-up fill it; the
// Simulation copies it to the device. No Kokkos here.
#pragma once
#include <string>
#include <vector>

#include "contacts/accumulation.hpp"
#include "core/vec3.hpp"
#include "laws/pair_params.hpp"
#include "particles/particle_spec.hpp"
#include "walls/wall_spec.hpp"

namespace tumble {

struct WallInput {
  WallSpec spec;
  std::string name;
  std::vector<double> phi;   // grid walls: node values
  std::vector<double> grad;  // grid walls: node gradients (3 per node)
};

// Rigid rotation of the blender body about a fixed lab axis.
struct RotationSchedule {
  bool enabled = false;
  Vec3 axis{1, 0, 0};   // unit
  Vec3 centre{0, 0, 0};
  double omega = 0.0;      // final angular speed, rad/s
  double ramp_time = 0.0;  // linear ramp from rest
  double start_time = 0.0; // rotation starts here (after settling)

  double speed_at(double t) const {
    if (!enabled || t <= start_time) return 0.0;
    const double s = t - start_time;
    return ramp_time > 0.0 && s < ramp_time ? omega * s / ramp_time : omega;
  }
  double angle_at(double t) const {
    if (!enabled || t <= start_time) return 0.0;
    const double s = t - start_time;
    if (ramp_time > 0.0 && s < ramp_time) return 0.5 * omega * s * s / ramp_time;
    return 0.5 * omega * ramp_time + omega * (s - ramp_time);
  }
};

struct Model {
  std::vector<laws::Material> particle_materials;
  std::vector<laws::Material> wall_materials;
  laws::Interaction particle_particle{};
  laws::Interaction particle_wall{};
  std::vector<ParticleSpec> particles;
  std::vector<WallInput> walls;
  RotationSchedule rotation;
  Vec3 gravity{0.0, 0.0, -9.81};
  double dt = 0.0;
  double skin = 0.0;          // neighbour-list skin, m
  int reorder_every = 10;     // re-order particles by cell every this many list builds (0: never)
  Accumulation accumulation = Accumulation::deterministic;
  int check_every = 50;       // steps between escape/NaN checks
};

}  // namespace tumble
