// CSV tables (io/csv_reader, io/csv_writer): numbers read back exactly, text
// cells survive quoting, a restart continues a trajectory from its
// checkpoint, and malformed tables name the file, line and column.
#include <catch2/catch.hpp>

#include <cmath>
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
  CHECK(same_bits(t.row_numbers(0), values));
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
  // Cells are parsed when asked for, so the bad one shows when its row is.
  const CsvTable t = read_csv(dir + "/t.csv");
  CHECK(t.row_numbers(0) == std::vector<double>{1, 0.5});
  REQUIRE_THROWS_WITH(t.row_numbers(1), Contains(dir + "/t.csv:3: column 'time': 'abc' is not a number"));
  REQUIRE_THROWS_WITH(t.column("time"), Contains(dir + "/t.csv:3: column 'time'"));
  write_bytes(dir + "/u.csv", "step,time\n1\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/u.csv"), Contains("u.csv:2: 1 fields, the header has 2"));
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

TEST_CASE("CSV text cells survive quoting, also across lines; comments and blank lines are skipped", "[io]") {
  const std::string dir = fresh_directory("csv_text");
  const std::vector<std::string> texts = {"plain", "a, b", "say \"flat\"", "two\nlines", " padded ", "#hash", ""};
  std::string file = "# written by hand\nid,text\n\n";
  for (std::size_t i = 0; i < texts.size(); ++i) file += std::to_string(i) + "," + csv_field(texts[i]) + "\r\n";
  write_bytes(dir + "/t.csv", file);
  const CsvTable t = read_csv(dir + "/t.csv");
  REQUIRE(t.rows.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    CHECK(t.text(i, "text") == texts[i]);
    CHECK(t.integer(i, "id") == static_cast<int>(i));
  }
  // Line numbers count the physical lines: the row after the two-line cell
  // starts one line later.
  CHECK(t.lines[3] == 7);
  CHECK(t.lines[4] == 9);
  CHECK(t.where(4) == dir + "/t.csv:9: ");
}

TEST_CASE("CSV cells are parsed on request, and refused with the file, line and column", "[io]") {
  const std::string dir = fresh_directory("csv_cells");
  write_bytes(dir + "/t.csv", "n,x,s\n3,nan,ok\n+4, 1.5 ,x\n2.5,inf,y\n");
  const CsvTable t = read_csv(dir + "/t.csv");
  CHECK(t.integer(0, "n") == 3);
  CHECK(t.integer(1, "n") == 4);
  CHECK(t.finite_number(1, "x") == 1.5);
  CHECK(std::isnan(t.number(0, "x")));
  CHECK(std::isinf(t.number(2, "x")));
  REQUIRE_THROWS_WITH(t.finite_number(0, "x"), Contains(dir + "/t.csv:2: column 'x': 'nan' is not a finite number"));
  REQUIRE_THROWS_WITH(t.integer(2, "n"), Contains("t.csv:4: column 'n': '2.5' is not an integer"));
  REQUIRE_THROWS_WITH(t.number(0, "s"), Contains("t.csv:2: column 's': 'ok' is not a number"));
  REQUIRE_THROWS_WITH(t.column_index("y"), Contains("t.csv: no column 'y'"));
  REQUIRE_THROWS_WITH(t.require_columns({"n", "y", "z"}), Contains("t.csv: missing column(s) y, z"));
}

TEST_CASE("CSV headers must be unique and complete, quotes closed", "[io]") {
  const std::string dir = fresh_directory("csv_header");
  write_bytes(dir + "/dup.csv", "a,b,a\n1,2,3\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/dup.csv"), Contains("dup.csv:1: duplicate column 'a'"));
  write_bytes(dir + "/hole.csv", "a,,b\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/hole.csv"), Contains("hole.csv:1: empty column name"));
  write_bytes(dir + "/empty.csv", "# nothing\n\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/empty.csv"), Contains("empty.csv: empty file, no header"));
  write_bytes(dir + "/quote.csv", "a,b\n1,\"open\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/quote.csv"), Contains("quote.csv:2: unterminated quoted field"));
  write_bytes(dir + "/after.csv", "a,b\n1,\"x\"y\n");
  REQUIRE_THROWS_WITH(read_csv(dir + "/after.csv"), Contains("after.csv:2: text after the closing quote"));
  REQUIRE_THROWS_WITH(CsvWriter(dir + "/w.csv", {"#step", "x"}), Contains("starts with '#'"));
  REQUIRE_THROWS_WITH(CsvWriter(dir + "/w.csv", {"step ", "x"}), Contains("starts or ends with a blank"));
}
