// particles/checkpoint_checks: see checkpoint_checks.hpp.
#include "particles/checkpoint_checks.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tumble {

void check_particle_arrays(const StateArrays& a, int n, int materials, int walls) {
  if (n < 0) throw std::runtime_error("particle count " + std::to_string(n) + " is negative");
  const auto rows = static_cast<std::size_t>(n);
  const auto& ids = a.int64("id", rows, 1).values;
  std::vector<char> seen(rows, 0);
  for (std::size_t i = 0; i < rows; ++i) {
    if (ids[i] < 0 || ids[i] >= n || seen[ids[i]])
      throw std::runtime_error("id[" + std::to_string(i) + "] = " + std::to_string(ids[i]) + " (ids must be 0.." +
                               std::to_string(n - 1) + ", each once)");
    seen[ids[i]] = 1;
  }
  for (const std::int32_t m : a.int32("material", rows, 1).values)
    if (m < 0 || m >= materials) throw std::runtime_error("material " + std::to_string(m) + " is not one of the case's");
  a.real("wall_history", rows * static_cast<std::size_t>(walls), 3);
  for (const auto& [name, table] : a.reals)
    for (std::size_t k = 0; k < table.values.size(); ++k)
      if (!std::isfinite(table.values[k]))
        throw std::runtime_error(name + "[" + std::to_string(k) + "] = " + std::to_string(table.values[k]) +
                                 " is not finite");
  for (const char* name : {"radius", "inv_mass", "inv_inertia"}) {
    const auto& values = a.real(name, rows, 1).values;
    for (std::size_t i = 0; i < rows; ++i)
      if (!(values[i] > 0.0))
        throw std::runtime_error(std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(values[i]) +
                                 " (must be positive)");
  }
  for (const std::int32_t sp : a.int32("species", rows, 1).values)
    if (sp < 0) throw std::runtime_error("species " + std::to_string(sp) + " is negative");
}

}  // namespace tumble
