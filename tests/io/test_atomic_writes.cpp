// Every writer goes through a temporary: success leaves no temporary behind,
// and a writer that fails part way leaves the previous file byte for byte.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "io/array_bundle.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/snapshots.hpp"
#include "io_test_support.hpp"

using Catch::Matchers::Contains;
using namespace tumble::io;
using namespace tumble::io::testing;
namespace fs = std::filesystem;

TEST_CASE("a successful bundle write leaves no temporary file", "[io]") {
  const std::string dir = fresh_directory("atomic_success");
  ArrayBundle b;
  b.set_doubles("position", {1, 2, 3}, 3);
  write_bundle(dir + "/checkpoint.h5", b);
  write_bundle(dir + "/checkpoint.h5", b);  // over an existing file, too
  CHECK(temporaries_in(dir).empty());
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("a bundle write that fails mid-file leaves the old checkpoint unchanged", "[io]") {
  const std::string dir = fresh_directory("atomic_failure");
  const std::string path = dir + "/checkpoint.h5";
  ArrayBundle good;
  good.set_doubles("position", {1, 2, 3}, 3);
  good.int64_attributes["step"] = 100;
  write_bundle(path, good);
  const std::string before = file_bytes(path);

  // "a" is written first (maps are sorted), then "b" is found malformed: the
  // temporary already holds data when the writer throws.
  ArrayBundle bad;
  bad.set_doubles("a", std::vector<double>(3000, 1.0), 3);
  bad.double_arrays["b"] = Table<double>{{1, 2, 3, 4}, 3};
  REQUIRE_THROWS_WITH(write_bundle(path, bad), Contains("bundle " + path) && Contains("'b' has 4 values"));
  CHECK(file_bytes(path) == before);
  CHECK(temporaries_in(dir).empty());

  // A name used twice is caught before the temporary is even created.
  ArrayBundle clash;
  clash.double_arrays["x"] = Table<double>{{1}, 1};
  clash.int32_arrays["x"] = Table<std::int32_t>{{1}, 1};
  REQUIRE_THROWS_WITH(write_bundle(path, clash), Contains("name 'x' is used by two types"));
  CHECK(file_bytes(path) == before);
  CHECK(temporaries_in(dir).empty());
}

TEST_CASE("a snapshot series directory holds only frames and the XDMF", "[io]") {
  const std::string dir = fresh_directory("atomic_series");
  SnapshotSeries series(dir);
  SnapshotFrame f;
  f.n = 1;
  f.position = f.position_body = f.velocity = f.angular_velocity = {0, 0, 0};
  f.radius = {1e-3};
  f.species = {0};
  f.id = {7};
  series.append(f);
  series.append(f);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"particles.xdmf", "particles_000000.h5", "particles_000001.h5"});
}

TEST_CASE("a CSV table replaces the old file only when finished", "[io]") {
  const std::string dir = fresh_directory("atomic_csv");
  const std::string path = dir + "/trajectory.csv";
  write_bytes(path, "old,content\n1,2\n");
  {
    CsvWriter w(path, {"step", "x"});
    w.write_row({1, 2});
    CHECK(file_bytes(path) == "old,content\n1,2\n");  // still the old table
    CHECK(fs::exists(w.partial_path()));
    w.finish();
  }
  CHECK(file_bytes(path) == "step,x\n1,2\n");
  CHECK_FALSE(fs::exists(path + ".partial"));
}

TEST_CASE("a file that cannot be written is an OutputError naming it, and leaves nothing behind", "[io]") {
  const std::string dir = fresh_directory("atomic_output_error");
  const std::string missing = dir + "/no_such_folder/mixing.csv";
  REQUIRE_THROWS_AS(write_file_atomically(missing, "revolutions\n0\n"), tumble::OutputError);
  REQUIRE_THROWS_WITH(write_file_atomically(missing, "x"), Contains(missing));
  ArrayBundle b;
  b.set_doubles("position", {1, 2, 3}, 3);
  REQUIRE_THROWS_AS(write_bundle(dir + "/no_such_folder/checkpoint.h5", b), tumble::OutputError);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 0);
}
