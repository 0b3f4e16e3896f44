// config/model_builder: an explicit case (particles and plane walls listed
// in the file) turned into a Simulation's Model, with the checks that need
// the whole case: the time step against the contact times, particles behind
// a wall, overlapping particles. Host only.
#pragma once
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "model/model.hpp"
#include "laws/time_step.hpp"

namespace tumble::config {

// The tightest limits over the case's particle materials (each at its
// smallest radius) and their contacts with the walls' materials, at
// [simulation] characteristic_speed.
laws::TimeStepLimits case_time_step_limits(const CaseConfig& c);
// [[contact.pair]] entries merged with the class values they override
// (resolved when the case is read).
std::vector<MaterialPairContact> material_pair_contacts(const CaseConfig& c);
// The normal damping coefficients of the case's contact classes and pairs.
std::vector<double> case_damping(const CaseConfig& c);
// Empty, or a warning naming simulation.time_step when the step given in
// the case lets a restitution miss by more than laws::restitution_tolerance.
std::string case_time_step_warning(const CaseConfig& c);

// The parts of a Model every case shares: materials (one table for
// particles and walls, so indices are the names' indices), interactions,
// gravity, accumulation, check and re-order intervals. No particles, walls
// or time step.
Model common_model(const CaseConfig& c);

// Throws InputError if c is a blender case, or on an unsafe time step, a
// particle whose centre is behind a plane wall, or two particles overlapping
// by more than 1 % of the smaller radius.
Model build_explicit_model(const CaseConfig& c);

}  // namespace tumble::config
