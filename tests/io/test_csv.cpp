// CSV tables: numbers read back exactly, a restart continues a trajectory
// from its checkpoint, and malformed tables name the file, line and column.
#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>

#include "io/csv_reader.hpp"
#include "io/csv_writer.hpp"
#include "io_test_support.hpp"

using Catch::Matchers::Contains;
using namespace tumble::io;
using namespace tumble::io::testing;
namespace fs = std::filesystem;

TEST_CASE("CSV numbers read back bit for bit", "[io]") {
  const std::string dir = fresh_directory("csv_roundtrip");
  const std::vector<double> values = {0.1, -0.0, std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(), 1.0 / 3.0, -123456789012345678.0};
  CsvWriter w(dir + "/mixing.csv", {"a", "b", "c", "d", "e", "f"});
  w.write_row(values);
  w.write_row({1, 2, 3, 4, 5, 6});
  w.finish();
  const CsvTable t = read_csv(dir + "/mixing.csv");
  CHECK(t.columns == std::vector<std::string>{"a", "b", "c", "d", "e", "f"});
  REQUIRE(t.rows.size() == 2);
  CHECK(same_bits(t.rows[0], values));
  CHECK(t.column("f")[1] == 6);
}

TEST_CASE("CSV rows of the wrong width are refused", "[io]") {
  const std::string dir = fresh_directory("csv_width");
  CsvWriter w(dir + "/t.csv", {"step", "time"});
  REQUIRE_THROWS_WITH(w.write_row({1, 2, 3}), Contains("row of 3 values, the header has 2 columns"));
  REQUIRE_THROWS_WITH(CsvWriter(dir + "/u.csv", {"a,b"}), Contains("column name 'a,b'"));
}

TEST_CASE("CSV reader names the file, line and column of a bad cell", "[io]") {
  const std::string dir = fresh_directory("csv_bad_cell");
  write_bytes(dir + "/t.csv", "step,time\n1,0.5\n2,abc\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/t.csv"), Contains(dir + "/t.csv:3: column 'time': 'abc' is not a number"));
  write_bytes(dir + "/u.csv", "step,time\n1\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/u.csv"), Contains("u.csv:2: 1 cells, the header has 2"));
  REQUIRE_THROWS_WITH(read_csv(dir + "/none.csv"), Contains("none.csv: cannot open"));
}

TEST_CASE("a trajectory resumed at a checkpoint keeps the rows up to it and drops a torn last line", "[io]") {
  const std::string dir = fresh_directory("csv_resume");
  const std::string path = dir + "/trajectory.csv";
  {
    CsvWriter w(path, {"step", "x"});
    for (int s = 0; s < 5; ++s) w.write_row({static_cast<double>(s * 100), 0.5 * s});
    // no finish(): as if the run had crashed
  }
  REQUIRE(fs::exists(path + ".partial"));
  CHECK_FALSE(fs::exists(path));
  {  // the crash also tore a row in half
    std::string bytes = file_bytes(path + ".partial");
    write_bytes(path + ".partial", bytes + "500,2.");
  }
  CsvWriter w = CsvWriter::resume(path, {"step", "x"}, "step", 200);
  CHECK(w.rows() == 3);
  w.write_row({300, 42});
  w.finish();
  CHECK_FALSE(fs::exists(path + ".partial"));
  const CsvTable t = read_csv(path);
  CHECK(t.column("step") == std::vector<double>{0, 100, 200, 300});
  CHECK(t.column("x") == std::vector<double>{0, 0.5, 1.0, 42});

  REQUIRE_THROWS_WITH(CsvWriter::resume(path, {"step", "y"}, "step", 1),
                      Contains("header 'step,x' differs from 'step,y'"));
}
