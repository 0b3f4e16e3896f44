// libFuzzer target: the checkpoint reader on arbitrary bytes, as
// `tumble run --resume` meets a damaged checkpoint.h5: the bytes become a
// file, app::read_checkpoint reads it (HDF5, the Fletcher-32 checksums, the
// attributes), then the checks Simulation::restore makes before anything
// indexes with the arrays (particles/checkpoint_checks, contacts/
// saved_list, in both list layouts). Every input must end in one of:
//   - a tumble::InputError (what read_checkpoint says of a damaged file),
//   - a std::runtime_error from the checks (restore turns it into an
//     InputError naming the array),
//   - a checkpoint that passed the checks; then the invariants the engine
//     relies on are checked once more here, written independently, and a
//     violation aborts (a finding: the checks let through what can crash).
// Anything else (another exception such as std::bad_alloc, a crash, a
// sanitizer report, a hang, an allocation over the RSS limit) is a finding.
// Built and run by scripts/run-fuzz; seeded with tests/fuzz/checkpoint_seeds
// (tests/cli/cases/tiny_blender.toml shrunk to 40 beads: one particle
// material, two walls, the half and the full list layout).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/checkpoint_file.hpp"
#include "contacts/saved_list.hpp"
#include "core/error.hpp"
#include "particles/checkpoint_checks.hpp"

namespace {

// The seeds' case: tiny_blender has one particle material and two walls
// (the vessel's grid and the baffle's).
constexpr int seed_materials = 1;
constexpr int seed_walls = 2;

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "checkpoint_reader_fuzz: accepted a checkpoint whose %s\n", what);
  std::abort();
}

// What the engine indexes with, checked without the checks' code.
void check_invariants(const tumble::SimulationCheckpoint& c, const tumble::SavedList& list) {
  const int n = c.n;
  const auto& ids = c.arrays.int64s.at("id").values;
  require(static_cast<int>(ids.size()) == n, "id array is not one per particle");
  std::vector<int> count(n, 0);
  for (const auto id : ids) {
    require(id >= 0 && id < n, "ids leave 0..n-1");
    ++count[id];
  }
  for (const int k : count) require(k == 1, "ids repeat");
  require(static_cast<int>(list.offsets.size()) == n + 1 && list.offsets[0] == 0, "list offsets do not start at 0");
  for (int i = 0; i < n; ++i) require(list.offsets[i] <= list.offsets[i + 1], "list offsets fall");
  require(list.offsets[n] == static_cast<int>(list.partners.size()), "list offsets do not end at the partner count");
  require(list.history.size() == 3 * list.partners.size(), "list history is not 3 values a partner");
  for (int i = 0; i < n; ++i)
    for (int e = list.offsets[i]; e < list.offsets[i + 1]; ++e)
      require(list.partners[e] >= 0 && list.partners[e] < n && list.partners[e] != i, "list partners leave 0..n-1");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/tumble-checkpoint-fuzz-" + std::to_string(::getpid()) + ".h5";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    const bool whole = std::fwrite(data, 1, size, f) == size;
    if (std::fclose(f) != 0 || !whole) std::abort();  // the harness's own failure, not a finding
  } else {
    std::abort();
  }
  tumble::app::RunProgress progress;
  tumble::SimulationCheckpoint c;
  try {
    c = tumble::app::read_checkpoint(path, progress);
  } catch (const tumble::InputError&) {
    return 0;  // refused as damaged, with the file named
  }
  for (const bool half : {true, false}) {
    try {
      tumble::check_particle_arrays(c.arrays, c.n, seed_materials, seed_walls);
      check_invariants(c, tumble::read_saved_list(c.arrays, c.n, half));
    } catch (const std::runtime_error&) {
      // refused naming the array (restore's InputError)
    }
  }
  return 0;
}
