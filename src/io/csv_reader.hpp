// io/csv_reader: reads the numeric CSV that CsvWriter writes (header of
// names, rows of numbers), for tests, `tumble analyze` and resume().
#pragma once
#include <string>
#include <vector>

namespace tumble::io {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  // The values of one column; throws naming the column if it is absent.
  std::vector<double> column(const std::string& name) const;
  std::size_t column_index(const std::string& name) const;
  // Error messages name this, e.g. "trajectory.csv".
  std::string path;
};

struct CsvReadOptions {
  // A crash can leave the last line half written (no final line break);
  // resume() drops such a line instead of failing.
  bool drop_torn_last_line = false;
};

// Throws "<path>:<line>: ..." for a missing file, a row with the wrong
// number of cells or a cell that is not a number.
CsvTable read_csv(const std::string& path, const CsvReadOptions& options = {});

}  // namespace tumble::io
