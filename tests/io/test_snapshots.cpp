// Snapshot series: frames read back exactly, a restart continues the series
// where its checkpoint was taken, and the XDMF index lists exactly the frames
// on disk with their times.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "io/array_bundle.hpp"
#include "io/snapshots.hpp"
#include "io_test_support.hpp"

using Catch::Matchers::Contains;
using namespace tumble::io;
using namespace tumble::io::testing;

namespace {

// Frame k of n particles; every value follows from (k, i) so a mix-up of
// frames or fields shows.
SnapshotFrame frame(int k, std::size_t n) {
  SnapshotFrame f;
  f.time = 0.1 * (k + 1);
  f.revolutions = f.time * 0.5;
  f.step = 1000L * (k + 1);
  f.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) * 1e-3;
    f.position.insert(f.position.end(), {x + k, 2 * x, 3 * x});
    f.position_body.insert(f.position_body.end(), {x, -2 * x, 0.5 * k});
    f.velocity.insert(f.velocity.end(), {0.01 * k, x, -x});
    f.angular_velocity.insert(f.angular_velocity.end(), {-0.0, 1e-310, x * k});
    f.radius.push_back(1e-3 * static_cast<double>(1 + i % 3));
    f.species.push_back(static_cast<int>(i % 2));
    f.id.push_back(1000000000000LL + static_cast<long long>(i));
  }
  return f;
}

void require_equal(const SnapshotFrame& a, const SnapshotFrame& b) {
  CHECK(same_bits(a.time, b.time));
  CHECK(same_bits(a.revolutions, b.revolutions));
  CHECK(a.step == b.step);
  CHECK(a.n == b.n);
  CHECK(same_bits(a.position, b.position));
  CHECK(same_bits(a.position_body, b.position_body));
  CHECK(same_bits(a.velocity, b.velocity));
  CHECK(same_bits(a.angular_velocity, b.angular_velocity));
  CHECK(same_bits(a.radius, b.radius));
  CHECK(a.species == b.species);
  CHECK(a.id == b.id);
}

// The values of <Time Value="..."/> in document order; enough XML parsing to
// see what ParaView's time slider would offer.
std::vector<double> xdmf_times(const std::string& xml) {
  std::vector<double> times;
  const std::string key = "<Time Value=\"";
  for (auto at = xml.find(key); at != std::string::npos; at = xml.find(key, at + 1))
    times.push_back(std::strtod(xml.c_str() + at + key.size(), nullptr));
  return times;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a snapshot frame reads back exactly as written", "[io]") {
  const std::string dir = fresh_directory("snapshot_frame");
  const SnapshotFrame written = frame(2, 17);
  write_snapshot(dir + "/one.h5", written);
  require_equal(written, read_snapshot(dir + "/one.h5"));
}

TEST_CASE("a series reopened after 3 frames continues with a 4th and lists all 4 in the XDMF", "[io]") {
  const std::string dir = fresh_directory("snapshot_series");
  {
    SnapshotSeries series(dir);
    for (int k = 0; k < 3; ++k) series.append(frame(k, 10 + k));
    CHECK(series.frames() == 3);
  }
  SnapshotSeries series = SnapshotSeries::reopen(dir);
  CHECK(series.frames() == 3);
  const std::string fourth = series.append(frame(3, 13));
  CHECK(fourth == dir + "/particles_000003.h5");
  CHECK(series.frames() == 4);

  const std::vector<std::string> listed = list_snapshot_frames(dir);
  REQUIRE(listed.size() == 4);
  CHECK(listed == series.frame_paths());
  for (int k = 0; k < 4; ++k) require_equal(frame(k, 10 + k), read_snapshot(listed[k]));

  const std::string xml = file_bytes(series.xdmf_path());
  CHECK(count(xml, "GridType=\"Uniform\"") == 4);
  CHECK(count(xml, "CollectionType=\"Temporal\"") == 1);
  const std::vector<double> times = xdmf_times(xml);
  REQUIRE(times.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(same_bits(times[k], 0.1 * (k + 1)));
  CHECK(xml.find("particles_000003.h5:/position") != std::string::npos);
  CHECK(xml.find("NumberOfElements=\"13\"") != std::string::npos);
  CHECK(temporaries_in(dir).empty());
}

TEST_CASE("reopening at a checkpoint step drops the frames written after it", "[io]") {
  const std::string dir = fresh_directory("snapshot_restart");
  {
    SnapshotSeries series(dir);
    for (int k = 0; k < 4; ++k) series.append(frame(k, 5));  // steps 1000..4000
  }
  SnapshotSeries series = SnapshotSeries::reopen(dir, "particles", 2500);
  CHECK(series.frames() == 2);
  CHECK(list_snapshot_frames(dir).size() == 2);
  CHECK(xdmf_times(file_bytes(series.xdmf_path())).size() == 2);
  CHECK(series.append(frame(2, 5)) == dir + "/particles_000002.h5");
  CHECK(list_snapshot_frames(dir).size() == 3);
}

TEST_CASE("a new series refuses a directory that holds frames of another run", "[io]") {
  const std::string dir = fresh_directory("snapshot_refuse");
  SnapshotSeries(dir).append(frame(0, 3));
  REQUIRE_THROWS_WITH(SnapshotSeries(dir), Contains("already holds 1 frames"));
  SnapshotSeries::remove(dir);
  CHECK(list_snapshot_frames(dir).empty());
  CHECK_NOTHROW(SnapshotSeries(dir));
}

TEST_CASE("reopening a directory without frames starts an empty series", "[io]") {
  const std::string dir = fresh_directory("snapshot_reopen_empty") + "/not_yet";
  SnapshotSeries series = SnapshotSeries::reopen(dir);
  CHECK(series.frames() == 0);
  CHECK(series.append(frame(0, 2)) == dir + "/particles_000000.h5");
}

TEST_CASE("a frame with a field of the wrong length is refused before anything is written", "[io]") {
  const std::string dir = fresh_directory("snapshot_bad_field");
  SnapshotFrame f = frame(0, 4);
  f.radius.pop_back();
  REQUIRE_THROWS_WITH(write_snapshot(dir + "/bad.h5", f), Contains("field 'radius' has 3 values, expected 4"));
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.h5"));
  CHECK(temporaries_in(dir).empty());
}

TEST_CASE("read_snapshot refuses an HDF5 file that is not a snapshot", "[io]") {
  const std::string dir = fresh_directory("snapshot_not_snapshot");
  ArrayBundle b;
  b.set_doubles("position", {1, 2, 3}, 3);
  write_bundle(dir + "/checkpoint.h5", b);
  REQUIRE_THROWS_WITH(read_snapshot(dir + "/checkpoint.h5"),
                      Contains("snapshot " + dir + "/checkpoint.h5: not a tumble snapshot"));
}
