// model/wall_input: one wall as the host describes it to a Simulation: the
// plain WallSpec plus, for grid walls, the node values and gradients that the
// Simulation copies to the device. No Kokkos here.
#pragma once
#include <string>
#include <vector>

#include "walls/wall_spec.hpp"

namespace tumble {

struct WallInput {
  WallSpec spec;
  std::string name;
  std::vector<double> phi;   // grid walls: node values
  std::vector<double> grad;  // grid walls: node gradients (3 per node)
};

}  // namespace tumble
