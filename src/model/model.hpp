// model/model: everything a Simulation is made from, as plain host data. The
// case reader (config/) and the blender set-up (app/) build it; integration/
// consumes it and copies it to the device. No Kokkos, no Eigen, no toml++.
#pragma once
#include <vector>

#include "core/vec3.hpp"
#include "laws/pair_params.hpp"
#include "model/accumulation.hpp"
#include "model/material_pairs.hpp"
#include "model/rotation_schedule.hpp"
#include "model/wall_input.hpp"
#include "particles/particle_spec.hpp"

namespace tumble {

struct Model {
  std::vector<laws::Material> particle_materials;
  std::vector<laws::Material> wall_materials;
  laws::Interaction particle_particle{};
  laws::Interaction particle_wall{};
  std::vector<MaterialPairContact> material_pairs;  // overrides of the two above for named pairs of materials
  std::vector<ParticleSpec> particles;
  std::vector<WallInput> walls;
  RotationSchedule rotation;
  Vec3 gravity{0.0, 0.0, -9.81};
  double dt = 0.0;
  double skin = 0.0;          // neighbour-list skin, m
  int reorder_every = 10;     // re-order particles by cell every this many list builds (0: never)
  Accumulation accumulation = Accumulation::deterministic;
  PairList pair_list = PairList::automatic;  // neighbour-list layout (model/accumulation.hpp)
  int check_every = 50;       // steps between escape/NaN checks
  // Keep every contact of the last force evaluation (Simulation::contacts;
  // contacts/contact_log.hpp): the explicit cases' contacts.csv and
  // trajectory overlaps. Off for the blender runs (a row per list entry).
  bool record_contacts = false;
};

}  // namespace tumble
