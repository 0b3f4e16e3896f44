// io/hdf5_file: the one place tumble touches the HDF5 C API. Owns RAII
// handles, silences HDF5's own error printing, and turns every failure into a
// std::runtime_error that names the file and the dataset or attribute.
// Everything tumble writes is flat: datasets and attributes on the root group,
// stored as little-endian IEEE doubles and two's-complement integers, so that
// h5py, ParaView and any HDF5 tool read them without tumble's help.
// Internal to src/io; the rest of tumble uses array_bundle and snapshots.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tumble::io::hdf5 {

// The element types tumble stores. Reads insist on the exact same type, so a
// value is never converted on the way in or out (restarts are bitwise).
enum class Element { float64, int32, int64 };

// One HDF5 identifier, closed with the function that matches its kind.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  ~Handle();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now and reports whether HDF5 accepted it; for files this is where
  // buffered data reaches the disk, so writers must check it.
  bool close();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

// Shape of a dataset: 1 or 2 dimensions.
struct Shape {
  std::vector<std::size_t> dims;
  std::size_t elements() const;
  long double elements_bound() const;  // the same product, without overflow (checks of damaged shapes)
  std::string text() const;  // "10x3"
};

struct DatasetInfo {
  std::string name;
  Element element;
  Shape shape;
};

// Optional filters. gzip and checksums need chunked storage; both are off by
// default because contiguous storage is fastest to write and to read.
struct Filters {
  int gzip_level = 0;      // 0 = off, 1..9
  bool checksum = false;   // Fletcher-32 per chunk: detects damaged data
};

// A file opened for writing (created, truncating) or reading. `label` starts
// every error message, e.g. "checkpoint /run/checkpoint_000100.h5".
class File {
 public:
  // `sealed`: with a user block that close() fills with a whole-file
  // checksum (io/file_seal), for files tumble reads back. open_read checks
  // the seal of a sealed file before HDF5 parses it.
  static File create(const std::string& path, const std::string& label, bool sealed = false);
  static File open_read(const std::string& path, const std::string& label);

  const std::string& label() const { return label_; }

  void write_dataset(const std::string& name, Element element, const Shape& shape,
                     const void* data, const Filters& filters = {});
  void write_attribute(const std::string& name, double value);
  void write_attribute(const std::string& name, std::int64_t value);
  void write_attribute(const std::string& name, const std::string& value);

  // Datasets and attributes of the root group, sorted by name.
  std::vector<DatasetInfo> datasets() const;
  std::vector<std::string> attribute_names() const;
  bool has_dataset(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  DatasetInfo dataset_info(const std::string& name) const;

  // Reads a whole dataset into `out`, which must hold shape.elements() values
  // of `element`; throws if the stored type or shape differs.
  void read_dataset(const std::string& name, Element element, const Shape& shape, void* out) const;

  enum class AttributeKind { float64, int64, string };
  AttributeKind attribute_kind(const std::string& name) const;
  double read_double_attribute(const std::string& name) const;
  std::int64_t read_int64_attribute(const std::string& name) const;
  std::string read_string_attribute(const std::string& name) const;

  // Flushes and closes (and seals a sealed file); throws if HDF5 could not
  // complete the file.
  void close();

 private:
  File(Handle file, std::string label) : file_(std::move(file)), label_(std::move(label)) {}
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_write(const std::string& what) const;  // OutputError: the disk refused the data
  Handle open_attribute(const std::string& name) const;

  Handle file_;
  std::string label_;
  std::string seal_path_;  // set for a sealed file: sealed by close()
};

}  // namespace tumble::io::hdf5
