#include "io/array_bundle.hpp"

#include <set>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

namespace tumble::io {
namespace {

template <class T>
void check_table(const std::string& label, const std::string& name, const Table<T>& t) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::runtime_error(label + ": array name '" + name + "' is empty or contains '/'");
  if (t.cols <= 0 || t.values.size() % static_cast<std::size_t>(t.cols) != 0)
    throw std::runtime_error(label + ": array '" + name + "' has " + std::to_string(t.values.size()) +
                             " values, not a multiple of " + std::to_string(t.cols) + " columns");
}

std::string shape_text(std::size_t rows, int cols) { return std::to_string(rows) + "x" + std::to_string(cols); }

template <class T>
const Table<T>& find_table(const std::map<std::string, Table<T>>& arrays, const ArrayBundle& b,
                           const std::string& name, const char* type) {
  auto it = arrays.find(name);
  if (it == arrays.end()) {
    if (b.has_array(name))
      throw std::runtime_error(b.label + ": array '" + name + "' is not of type " + type);
    throw std::runtime_error(b.label + ": dataset '" + name + "' missing");
  }
  return it->second;
}

template <class T>
const Table<T>& checked(const std::map<std::string, Table<T>>& arrays, const ArrayBundle& b,
                        const std::string& name, const char* type, int cols) {
  const Table<T>& t = find_table(arrays, b, name, type);
  if (t.cols != cols)
    throw std::runtime_error(b.label + ": array '" + name + "' has shape " + shape_text(t.rows(), t.cols) +
                             ", expected " + std::to_string(cols) + " columns");
  return t;
}

template <class T>
const std::vector<T>& checked(const std::map<std::string, Table<T>>& arrays, const ArrayBundle& b,
                              const std::string& name, const char* type, std::size_t rows, int cols) {
  const Table<T>& t = find_table(arrays, b, name, type);
  if (t.cols != cols || t.rows() != rows)
    throw std::runtime_error(b.label + ": array '" + name + "' has shape " + shape_text(t.rows(), t.cols) +
                             ", expected " + shape_text(rows, cols));
  return t.values;
}

template <class Map>
const typename Map::mapped_type& find_attribute(const Map& m, const ArrayBundle& b, const std::string& name,
                                                const char* type) {
  auto it = m.find(name);
  if (it == m.end()) throw std::runtime_error(b.label + ": " + type + " attribute '" + name + "' missing");
  return it->second;
}

template <class T>
Table<T> read_table(const hdf5::File& file, const hdf5::DatasetInfo& info) {
  if (info.shape.dims.size() != 2)
    throw std::runtime_error(file.label() + ": dataset '" + info.name + "' has shape " + info.shape.text() +
                             ", expected 2 dimensions");
  Table<T> t;
  t.cols = static_cast<int>(info.shape.dims[1]);
  t.values.resize(info.shape.elements());
  file.read_dataset(info.name, info.element, info.shape, t.values.data());
  return t;
}

}  // namespace

void ArrayBundle::set_doubles(const std::string& name, std::vector<double> values, int cols) {
  if (has_array(name) && !double_arrays.count(name))
    throw std::runtime_error(label + ": array '" + name + "' already exists with another type");
  Table<double> t{std::move(values), cols};
  check_table(label, name, t);
  double_arrays[name] = std::move(t);
}

void ArrayBundle::set_int32s(const std::string& name, std::vector<std::int32_t> values, int cols) {
  if (has_array(name) && !int32_arrays.count(name))
    throw std::runtime_error(label + ": array '" + name + "' already exists with another type");
  Table<std::int32_t> t{std::move(values), cols};
  check_table(label, name, t);
  int32_arrays[name] = std::move(t);
}

void ArrayBundle::set_int64s(const std::string& name, std::vector<std::int64_t> values, int cols) {
  if (has_array(name) && !int64_arrays.count(name))
    throw std::runtime_error(label + ": array '" + name + "' already exists with another type");
  Table<std::int64_t> t{std::move(values), cols};
  check_table(label, name, t);
  int64_arrays[name] = std::move(t);
}

bool ArrayBundle::has_array(const std::string& name) const {
  return double_arrays.count(name) || int32_arrays.count(name) || int64_arrays.count(name);
}

const std::vector<double>& ArrayBundle::doubles(const std::string& name, std::size_t rows, int cols) const {
  return checked(double_arrays, *this, name, "float64", rows, cols);
}
const std::vector<std::int32_t>& ArrayBundle::int32s(const std::string& name, std::size_t rows, int cols) const {
  return checked(int32_arrays, *this, name, "int32", rows, cols);
}
const std::vector<std::int64_t>& ArrayBundle::int64s(const std::string& name, std::size_t rows, int cols) const {
  return checked(int64_arrays, *this, name, "int64", rows, cols);
}
const Table<double>& ArrayBundle::double_table(const std::string& name, int cols) const {
  return checked(double_arrays, *this, name, "float64", cols);
}
const Table<std::int32_t>& ArrayBundle::int32_table(const std::string& name, int cols) const {
  return checked(int32_arrays, *this, name, "int32", cols);
}
const Table<std::int64_t>& ArrayBundle::int64_table(const std::string& name, int cols) const {
  return checked(int64_arrays, *this, name, "int64", cols);
}

double ArrayBundle::double_attribute(const std::string& name) const {
  return find_attribute(double_attributes, *this, name, "float64");
}
std::int64_t ArrayBundle::int64_attribute(const std::string& name) const {
  return find_attribute(int64_attributes, *this, name, "int64");
}
const std::string& ArrayBundle::string_attribute(const std::string& name) const {
  return find_attribute(string_attributes, *this, name, "string");
}

void write_bundle(const std::string& path, const ArrayBundle& bundle, const BundleWriteOptions& options) {
  const std::string label = "bundle " + path;
  // Names shared between types would collide in the HDF5 root group; catch
  // it before any byte is written, with a message that says why.
  std::set<std::string> arrays, attributes;
  auto claim = [&](std::set<std::string>& used, const std::string& name, const char* kind) {
    if (!used.insert(name).second)
      throw std::runtime_error(label + ": " + kind + " name '" + name + "' is used by two types");
  };
  for (const auto& kv : bundle.double_arrays) claim(arrays, kv.first, "array");
  for (const auto& kv : bundle.int32_arrays) claim(arrays, kv.first, "array");
  for (const auto& kv : bundle.int64_arrays) claim(arrays, kv.first, "array");
  for (const auto& kv : bundle.double_attributes) claim(attributes, kv.first, "attribute");
  for (const auto& kv : bundle.int64_attributes) claim(attributes, kv.first, "attribute");
  for (const auto& kv : bundle.string_attributes) claim(attributes, kv.first, "attribute");

  write_bundle_with(path, options, [&](BundleWriter& w) {
    auto write_tables = [&](const auto& tables) {
      for (const auto& [name, t] : tables) {
        check_table(label, name, t);
        w.array(name, t.values.data(), t.rows(), t.cols);
      }
    };
    write_tables(bundle.double_arrays);
    write_tables(bundle.int32_arrays);
    write_tables(bundle.int64_arrays);
    for (const auto& [name, v] : bundle.double_attributes) w.attribute(name, v);
    for (const auto& [name, v] : bundle.int64_attributes) w.attribute(name, v);
    for (const auto& [name, v] : bundle.string_attributes) w.attribute(name, v);
  });
}

void BundleWriter::claim_array(const std::string& name, int cols) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::runtime_error(file_.label() + ": array name '" + name + "' is empty or contains '/'");
  if (cols <= 0)
    throw std::runtime_error(file_.label() + ": array '" + name + "' has " + std::to_string(cols) + " columns");
  if (!arrays_.insert(name).second)
    throw std::runtime_error(file_.label() + ": array name '" + name + "' is written twice");
}

void BundleWriter::claim_attribute(const std::string& name) {
  if (!attributes_.insert(name).second)
    throw std::runtime_error(file_.label() + ": attribute name '" + name + "' is written twice");
}

namespace {
hdf5::Shape table_shape(std::size_t rows, int cols) { return hdf5::Shape{{rows, static_cast<std::size_t>(cols)}}; }
}  // namespace

void BundleWriter::array(const std::string& name, const double* values, std::size_t rows, int cols) {
  claim_array(name, cols);
  file_.write_dataset(name, hdf5::Element::float64, table_shape(rows, cols), values,
                      hdf5::Filters{options_.gzip_level, options_.checksum});
}

void BundleWriter::array(const std::string& name, const std::int32_t* values, std::size_t rows, int cols) {
  claim_array(name, cols);
  file_.write_dataset(name, hdf5::Element::int32, table_shape(rows, cols), values,
                      hdf5::Filters{options_.gzip_level, options_.checksum});
}

void BundleWriter::array(const std::string& name, const std::int64_t* values, std::size_t rows, int cols) {
  claim_array(name, cols);
  file_.write_dataset(name, hdf5::Element::int64, table_shape(rows, cols), values,
                      hdf5::Filters{options_.gzip_level, options_.checksum});
}

void BundleWriter::attribute(const std::string& name, double value) {
  claim_attribute(name);
  file_.write_attribute(name, value);
}

void BundleWriter::attribute(const std::string& name, std::int64_t value) {
  claim_attribute(name);
  file_.write_attribute(name, value);
}

void BundleWriter::attribute(const std::string& name, const std::string& value) {
  claim_attribute(name);
  file_.write_attribute(name, value);
}

void write_bundle_with(const std::string& path, const BundleWriteOptions& options,
                       const std::function<void(BundleWriter&)>& fill) {
  const std::string label = "bundle " + path;
  write_via_temporary(path, [&](const std::string& tmp) {
    hdf5::File file = hdf5::File::create(tmp, label, /*sealed=*/true);  // read back by tumble
    BundleWriter writer(file, options);
    fill(writer);
    file.close();
  });
}

ArrayBundle read_bundle(const std::string& path, const std::string& what) {
  ArrayBundle b;
  b.label = what + " " + path;
  const hdf5::File file = hdf5::File::open_read(path, b.label);
  for (const hdf5::DatasetInfo& info : file.datasets()) {
    switch (info.element) {
      case hdf5::Element::float64: b.double_arrays[info.name] = read_table<double>(file, info); break;
      case hdf5::Element::int32: b.int32_arrays[info.name] = read_table<std::int32_t>(file, info); break;
      case hdf5::Element::int64: b.int64_arrays[info.name] = read_table<std::int64_t>(file, info); break;
    }
  }
  for (const std::string& name : file.attribute_names()) {
    switch (file.attribute_kind(name)) {
      case hdf5::File::AttributeKind::float64: b.double_attributes[name] = file.read_double_attribute(name); break;
      case hdf5::File::AttributeKind::int64: b.int64_attributes[name] = file.read_int64_attribute(name); break;
      case hdf5::File::AttributeKind::string: b.string_attributes[name] = file.read_string_attribute(name); break;
    }
  }
  return b;
}

}  // namespace tumble::io
