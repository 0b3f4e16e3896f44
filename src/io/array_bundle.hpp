// io/array_bundle: a named set of 2-D arrays and scalar attributes, stored as
// one HDF5 file. Checkpoints are bundles: the engine puts in every particle
// array, the contact history and the step and time, and a restart reads them
// back bit for bit (no type or layout conversions anywhere on the way). The
// grid cache files (geometry/grid_cache) are bundles too, written with
// BundleWriter straight from the grid and checked with Fletcher-32.
//
// File layout: one dataset per array on the root group, shape [rows, cols],
// float64 / int32 / int64 little-endian; one scalar attribute on the root
// group per attribute (float64, int64 or variable-length UTF-8 string).
// Array and attribute names are shared between types (one namespace each).
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tumble::io {

namespace hdf5 {
class File;
}

// A row-major table of `cols` columns; rows() = values.size() / cols.
template <class T>
struct Table {
  std::vector<T> values;
  int cols = 1;
  std::size_t rows() const { return cols > 0 ? values.size() / static_cast<std::size_t>(cols) : 0; }
};

struct ArrayBundle {
  std::map<std::string, Table<double>> double_arrays;
  std::map<std::string, Table<std::int32_t>> int32_arrays;
  std::map<std::string, Table<std::int64_t>> int64_arrays;
  std::map<std::string, double> double_attributes;
  std::map<std::string, std::int64_t> int64_attributes;
  std::map<std::string, std::string> string_attributes;

  // Starts every error message about this bundle: "checkpoint <path>" after
  // read_bundle, "bundle" for one built in memory.
  std::string label = "bundle";

  // Setters check that values.size() is a multiple of cols and that the name
  // is not already used by an array of another type.
  void set_doubles(const std::string& name, std::vector<double> values, int cols);
  void set_int32s(const std::string& name, std::vector<std::int32_t> values, int cols);
  void set_int64s(const std::string& name, std::vector<std::int64_t> values, int cols);

  bool has_array(const std::string& name) const;

  // Accessors that check the shape: throw "<label>: dataset 'x' missing" or
  // "<label>: array 'x' has shape 10x3, expected 12x3".
  const std::vector<double>& doubles(const std::string& name, std::size_t rows, int cols) const;
  const std::vector<std::int32_t>& int32s(const std::string& name, std::size_t rows, int cols) const;
  const std::vector<std::int64_t>& int64s(const std::string& name, std::size_t rows, int cols) const;
  // Same, for arrays whose row count is only known from the file (contact
  // history): checks the column count only.
  const Table<double>& double_table(const std::string& name, int cols) const;
  const Table<std::int32_t>& int32_table(const std::string& name, int cols) const;
  const Table<std::int64_t>& int64_table(const std::string& name, int cols) const;

  double double_attribute(const std::string& name) const;
  std::int64_t int64_attribute(const std::string& name) const;
  const std::string& string_attribute(const std::string& name) const;
};

struct BundleWriteOptions {
  int gzip_level = 0;     // 0 = off (default: fastest); 1..9 compress
  bool checksum = false;  // Fletcher-32 per chunk, so damaged data fails to read
};

// Writes the bundle atomically (temporary file, then rename): `path` holds
// either its old content or the complete new bundle.
void write_bundle(const std::string& path, const ArrayBundle& bundle,
                  const BundleWriteOptions& options = {});

// Writes a bundle array by array from memory the caller keeps, for data too
// large to copy into an ArrayBundle first (a 1 mm voxel grid of the tote is
// 0.7 GB). The file is the same as write_bundle's, and so are the checks.
// Pass exact types: std::int64_t{3}, not 3, for an int64 attribute.
class BundleWriter {
 public:
  // `values` holds rows * cols values, row-major.
  void array(const std::string& name, const double* values, std::size_t rows, int cols);
  void array(const std::string& name, const std::int32_t* values, std::size_t rows, int cols);
  void array(const std::string& name, const std::int64_t* values, std::size_t rows, int cols);
  void attribute(const std::string& name, double value);
  void attribute(const std::string& name, std::int64_t value);
  void attribute(const std::string& name, const std::string& value);

  BundleWriter(hdf5::File& file, const BundleWriteOptions& options) : file_(file), options_(options) {}

 private:
  void claim_array(const std::string& name, int cols);
  void claim_attribute(const std::string& name);

  hdf5::File& file_;
  BundleWriteOptions options_;
  std::set<std::string> arrays_, attributes_;
};

// Atomic like write_bundle: `fill` writes into the temporary file; if it
// throws, the temporary is removed and `path` keeps its old content.
void write_bundle_with(const std::string& path, const BundleWriteOptions& options,
                       const std::function<void(BundleWriter&)>& fill);

// Reads every array and attribute. `what` names the file in errors:
// "checkpoint <path>: cannot open", "checkpoint <path>: dataset 'x' missing".
ArrayBundle read_bundle(const std::string& path, const std::string& what = "checkpoint");

}  // namespace tumble::io
