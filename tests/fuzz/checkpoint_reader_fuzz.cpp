// libFuzzer target: reading a checkpoint back, as `tumble run --resume`
// meets a damaged checkpoint.h5. Two kinds of input, told apart by the
// first byte:
//   - a file (any first byte but 0x01; the seeds are real checkpoints): the
//     bytes become a file and app::read_checkpoint reads it (the whole-file
//     seal, HDF5, the Fletcher-32 checksums, the attributes), then the
//     checks Simulation::restore makes before anything indexes with the
//     arrays (particles/checkpoint_checks, contacts/saved_list, in both
//     list layouts). A file without tumble's seal (io/file_seal) is skipped:
//     such a file reaches libhdf5 unchecked, and libhdf5 1.10's own crashes
//     on damaged metadata (this fuzzer found two) are what the seal keeps
//     away from files tumble writes;
//   - 0x01 then arrays: the rest is decoded into the arrays of a checkpoint
//     of up to 40 particles (each array of the right size or one row off,
//     integers and reals from the bytes), so that the checks behind the seal
//     are fuzzed too, which a CRC-32 keeps the file inputs from reaching.
// Every input must end in a tumble::InputError (what read_checkpoint says of
// a damaged file), a std::runtime_error from the checks (restore turns it
// into an InputError naming the array), or a checkpoint that passed the
// checks; then the invariants the engine relies on are checked once more
// here, written independently, and a violation aborts (a finding: the
// checks let through what can crash). Anything else (another exception
// such as std::bad_alloc, a crash, a sanitizer report, a hang, an
// allocation over the RSS limit) is a finding.
// Built and run by scripts/run-fuzz; seeded with tests/fuzz/checkpoint_seeds
// (tests/cli/cases/tiny_blender.toml shrunk to 40 beads: one particle
// material, two walls, the half and the full list layout; made with
//   tumble --threads 1 run tests/cli/cases/tiny_blender.toml --out DIR
//     --set fill.count=40 --set blender.revolutions=0.05
//     --set fill.settle_time=0.05 --set neighbour.list=half|full
// and DIR/checkpoint.h5 copied to half_list.h5 / full_list.h5); inputs
// that once failed are kept in tests/fuzz/checkpoint_regressions/ and run
// first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include "app/checkpoint_file.hpp"
#include "contacts/saved_list.hpp"
#include "core/error.hpp"
#include "io/file_seal.hpp"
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


// The checks on arrays that passed or failed them, both list layouts.
void check_arrays(const tumble::SimulationCheckpoint& c) {
  for (const bool half : {true, false}) {
    try {
      tumble::check_particle_arrays(c.arrays, c.n, seed_materials, seed_walls);
      check_invariants(c, tumble::read_saved_list(c.arrays, c.n, half));
    } catch (const std::runtime_error&) {
      // refused naming the array (restore's InputError)
    }
  }
}

// Arrays of a checkpoint from the bytes: every array the engine saves, each
// of the size n implies or (when the bytes say so) one row off.
tumble::SimulationCheckpoint arrays_from(FuzzedDataProvider& in) {
  tumble::SimulationCheckpoint c;
  c.n = in.ConsumeIntegralInRange<int>(0, 40);
  auto rows = [&](std::size_t expected) {
    const int off = in.ConsumeIntegralInRange<int>(-1, 1);
    return in.ConsumeIntegralInRange<int>(0, 7) == 0 && (off > 0 || expected > 0) ? expected + off : expected;
  };
  auto reals = [&](const char* name, std::size_t n, int cols) {
    tumble::NamedTable<double>& t = c.arrays.reals[name];
    t.cols = cols;
    for (std::size_t k = 0, m = rows(n) * cols; k < m; ++k) t.values.push_back(in.ConsumeFloatingPoint<double>());
  };
  auto int32s = [&](const char* name, std::size_t n, int lo, int hi) {
    tumble::NamedTable<std::int32_t>& t = c.arrays.int32s[name];
    for (std::size_t k = 0, m = rows(n); k < m; ++k) t.values.push_back(in.ConsumeIntegralInRange<std::int32_t>(lo, hi));
  };
  const std::size_t n = static_cast<std::size_t>(c.n);
  {
    tumble::NamedTable<std::int64_t>& t = c.arrays.int64s["id"];
    for (std::size_t k = 0, m = rows(n); k < m; ++k) t.values.push_back(in.ConsumeIntegralInRange<std::int64_t>(-2, c.n + 1));
  }
  int32s("material", n, -1, seed_materials);
  int32s("species", n, -1, 2);
  for (const char* name : {"x", "v", "w", "force", "torque", "x_at_build"}) reals(name, n, 3);
  for (const char* name : {"radius", "inv_mass", "inv_inertia", "rolling", "wall_drive_torque"}) reals(name, n, 1);
  reals("wall_history", n * seed_walls, 3);
  // The list: counts per row, then partners anywhere from -1 to n.
  tumble::NamedTable<std::int32_t>& off = c.arrays.int32s["list_offsets"];
  int total = 0;
  off.values.push_back(in.ConsumeIntegralInRange<int>(0, 1) == 0 ? 0 : in.ConsumeIntegralInRange<int>(-2, 2));
  for (std::size_t i = 0; i < n; ++i) {
    total += in.ConsumeIntegralInRange<int>(in.ConsumeIntegralInRange<int>(0, 15) == 0 ? -2 : 0, 6);
    off.values.push_back(total);
  }
  const int entries = std::max(0, total + (in.ConsumeIntegralInRange<int>(0, 15) == 0 ? 1 : 0));
  int32s("list_partners", static_cast<std::size_t>(entries), -1, c.n);
  reals("list_history", static_cast<std::size_t>(entries), 3);
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && data[0] == 0x01) {
    FuzzedDataProvider in(data + 1, size - 1);
    check_arrays(arrays_from(in));
    return 0;
  }
  static const std::string path = "/tmp/tumble-checkpoint-fuzz-" + std::to_string(::getpid()) + ".h5";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    const bool whole = std::fwrite(data, 1, size, f) == size;
    if (std::fclose(f) != 0 || !whole) std::abort();  // the harness's own failure, not a finding
  } else {
    std::abort();
  }
  try {
    if (tumble::io::check_seal(path, "fuzz") == tumble::io::SealState::unsealed) return 0;
  } catch (const std::runtime_error&) {
    // refused by the seal; read_checkpoint must say so as an InputError
  }
  tumble::app::RunProgress progress;
  tumble::SimulationCheckpoint c;
  try {
    c = tumble::app::read_checkpoint(path, progress);
  } catch (const tumble::InputError&) {
    return 0;  // refused as damaged, with the file named
  }
  check_arrays(c);
  return 0;
}
