// Writes the snapshot series that check_snapshots.py reads with h5py (CTest
// entries io_write_sample, then io_h5py_reader). The values follow formulas
// that the script recomputes on its own; keep the two in step.
//   frame k = 0..3, n_k = 40 + 5k particles, i = 0..n_k-1, x_i = i * 1e-3
//   time = 0.1 (k+1), revolutions = 0.5 time, step = 1000 (k+1)
//   position = (x_i + 0.01 k, 2 x_i, 3 x_i); position_body = (x_i, -x_i, 0.5 k)
//   velocity = (0.1 k, x_i, -x_i); angular_velocity = (i, -i, k)
//   radius = 1e-3 (1 + i mod 3); species = i mod 2; id = 10^12 + i
// Frames 0-2 are written, the series reopened as after a restart, frame 3
// appended. A second series, "bad", differs in one position of frame 2 by
// one unit in the last place: the script must reject it.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "io/snapshots.hpp"

using namespace tumble::io;

namespace {

SnapshotFrame sample_frame(int k) {
  SnapshotFrame f;
  f.time = 0.1 * (k + 1);
  f.revolutions = 0.5 * f.time;
  f.step = 1000L * (k + 1);
  f.n = static_cast<std::size_t>(40 + 5 * k);
  for (std::size_t i = 0; i < f.n; ++i) {
    const double x = static_cast<double>(i) * 1e-3;
    const double di = static_cast<double>(i);
    f.position.insert(f.position.end(), {x + 0.01 * k, 2 * x, 3 * x});
    f.position_body.insert(f.position_body.end(), {x, -x, 0.5 * k});
    f.velocity.insert(f.velocity.end(), {0.1 * k, x, -x});
    f.angular_velocity.insert(f.angular_velocity.end(), {di, -di, static_cast<double>(k)});
    f.radius.push_back(1e-3 * static_cast<double>(1 + i % 3));
    f.species.push_back(static_cast<int>(i % 2));
    f.id.push_back(1000000000000LL + static_cast<long long>(i));
  }
  return f;
}

void write_series(const std::string& dir, bool with_error) {
  std::filesystem::remove_all(dir);
  {
    SnapshotSeries series(dir);
    for (int k = 0; k < 3; ++k) {
      SnapshotFrame f = sample_frame(k);
      if (with_error && k == 2) f.position[3 * 7] = std::nextafter(f.position[3 * 7], 1.0);
      series.append(f);
    }
  }
  SnapshotSeries series = SnapshotSeries::reopen(dir, "particles", 3000);
  series.append(sample_frame(3));
  REQUIRE(series.frames() == 4);
}

}  // namespace

TEST_CASE("sample snapshot series for the h5py reader is written", "[io-sample]") {
  const std::string root = std::string(TUMBLE_TEST_TMP) + "/io-sample";
  write_series(root + "/good", false);
  write_series(root + "/bad", true);
}
