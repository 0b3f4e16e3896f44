// Results do not depend on the number of OpenMP threads. CTest runs the
// [threads-run] case with --kokkos-threads=1, 2, 3 and 4; each writes the
// state of a small poured bed after 3000 steps (its bottom layers settled:
// about 230 touching pairs, many of them split between threads);
// [threads-compare] checks that the deterministic runs agree bitwise and
// the atomic runs to rounding.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "support/touching_pairs.hpp"

using namespace tumble;

#ifdef KOKKOS_ENABLE_OPENMP
namespace {
std::string state_file(const char* mode, int threads) {
  return std::string(TUMBLE_TEST_TMP) + "/threads_" + mode + "_" + std::to_string(threads) + ".txt";
}

void write_state(const HostParticles& h, const std::string& path) {
  std::vector<int> order(h.n);
  for (int i = 0; i < h.n; ++i) order[h.id[i]] = i;
  std::ofstream out(path);
  out << std::hexfloat;
  for (int i : order) {
    for (int k = 0; k < 3; ++k) out << h.x[3 * i + k] << " " << h.v[3 * i + k] << " " << h.w[3 * i + k] << " ";
    out << "\n";
  }
}

std::vector<double> read_state(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<double> values;
  std::string token;
  while (in >> token) values.push_back(std::strtod(token.c_str(), nullptr));
  return values;
}
}  // namespace

TEST_CASE("state after a short pour, written per thread count", "[threads-run]") {
  std::filesystem::create_directories(TUMBLE_TEST_TMP);
  const int threads = Kokkos::OpenMP::concurrency();
  for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
    auto bed = test::poured_box(400, 0.004, 0.03, 3, mode);
    Simulation<Kokkos::OpenMP> sim(bed.model);
    sim.run_steps(3000);
    const HostParticles h = sim.download();
    const int touching = test::touching_pairs(h);
    INFO(touching << " touching pairs");
    // 226 measured here (2026-12-18, both modes); the bound only asks that
    // the pour has settled into contact, with room for other compilers.
    CHECK(touching > 150);
    write_state(h, state_file(mode == Accumulation::atomic ? "atomic" : "deterministic", threads));
  }
}

TEST_CASE("results at 1 to 4 OpenMP threads agree: bitwise (deterministic), to rounding (atomic)", "[threads-compare]") {
  const auto d1 = read_state(state_file("deterministic", 1));
  const auto a1 = read_state(state_file("atomic", 1));
  REQUIRE(!d1.empty());
  for (int threads = 2; threads <= 4; ++threads) {
    INFO(threads << " threads against 1");
    const auto d = read_state(state_file("deterministic", threads));
    REQUIRE(d1.size() == d.size());
    for (std::size_t i = 0; i < d1.size(); ++i) REQUIRE(d1[i] == d[i]);
    const auto a = read_state(state_file("atomic", threads));
    REQUIRE(a1.size() == a.size());
    // Rounding differences grow in a granular flow (chaotic); 3000 steps
    // keep them far below the particle size and the velocity scale
    // (1.2e-9 at most over 2 to 4 threads here, 2026-12-18).
    double worst = 0;
    for (std::size_t i = 0; i < a1.size(); ++i) worst = std::max(worst, std::fabs(a1[i] - a[i]));
    CHECK(worst < 1e-6);
  }
}
#endif
