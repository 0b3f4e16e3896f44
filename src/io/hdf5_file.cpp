#include "io/hdf5_file.hpp"

#include "core/error.hpp"
#include "io/file_seal.hpp"
#include "io/provenance.hpp"

#include <filesystem>
#include <stdexcept>
#include <utility>

namespace tumble::io::hdf5 {
namespace {

// HDF5 prints its error stack to stderr by default; tumble reports errors
// itself. The guard restores whatever handler was installed before, so a
// caller that wants HDF5's printing (a debugging session) keeps it.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The most specific message on HDF5's error stack (e.g. "truncated file:
// eof = 800, ..."), so that a user sees why, not only that, a call failed.
std::string take_error_detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
        if (n == 0 && err && err->desc) *static_cast<std::string*>(out) = err->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail;
}

std::string with_detail(const std::string& what) {
  const std::string detail = take_error_detail();
  return detail.empty() ? what : what + " (HDF5: " + detail + ")";
}

hid_t file_type(Element e) {
  switch (e) {
    case Element::float64: return H5T_IEEE_F64LE;
    case Element::int32: return H5T_STD_I32LE;
    case Element::int64: return H5T_STD_I64LE;
  }
  return -1;
}

hid_t memory_type(Element e) {
  switch (e) {
    case Element::float64: return H5T_NATIVE_DOUBLE;
    case Element::int32: return H5T_NATIVE_INT32;
    case Element::int64: return H5T_NATIVE_INT64;
  }
  return -1;
}

const char* element_name(Element e) {
  switch (e) {
    case Element::float64: return "float64";
    case Element::int32: return "int32";
    case Element::int64: return "int64";
  }
  return "?";
}

// Classifies a stored type; false for anything tumble does not write.
bool classify(hid_t type, Element& out) {
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT && size == 8) {
    out = Element::float64;
    return true;
  }
  if (cls == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_2) {
    if (size == 4) out = Element::int32;
    else if (size == 8) out = Element::int64;
    else return false;
    return true;
  }
  return false;
}

std::vector<hsize_t> to_hsize(const Shape& s) { return {s.dims.begin(), s.dims.end()}; }

}  // namespace

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    close();
    id_ = std::exchange(other.id_, -1);
    closer_ = other.closer_;
  }
  return *this;
}

Handle::~Handle() { close(); }

bool Handle::close() {
  if (id_ < 0) return true;
  QuietErrors quiet;
  const bool ok = closer_(id_) >= 0;
  id_ = -1;
  if (!ok) H5Eclear2(H5E_DEFAULT);
  return ok;
}

std::size_t Shape::elements() const {
  std::size_t n = 1;
  for (std::size_t d : dims) n *= d;
  return n;
}

long double Shape::elements_bound() const {
  long double n = 1;
  for (std::size_t d : dims) n *= static_cast<long double>(d);
  return n;
}

std::string Shape::text() const {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? "x" : "") + std::to_string(dims[i]);
  return s.empty() ? "scalar" : s;
}

File File::create(const std::string& path, const std::string& label, bool sealed) {
  QuietErrors quiet;
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  if (!fcpl.valid() || (sealed && H5Pset_userblock(fcpl.get(), seal_block_bytes) < 0))
    throw OutputError(with_detail(label + ": cannot set up " + path));
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose);
  if (!f.valid()) throw OutputError(with_detail(label + ": cannot create " + path));
  File file(std::move(f), label);
  if (sealed) file.seal_path_ = path;
  // Every file says which build and command wrote it (io/provenance).
  const Provenance& p = provenance();
  if (!p.version.empty()) file.write_attribute("tumble_version", p.version);
  if (!p.command_line.empty()) file.write_attribute("command_line", p.command_line);
  return file;
}

File File::open_read(const std::string& path, const std::string& label) {
  QuietErrors quiet;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw std::runtime_error(label + ": cannot open: no such file");
  check_seal(path, label);  // a damaged sealed file never reaches libhdf5
  Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.valid())
    throw std::runtime_error(with_detail(label + ": cannot open (not an HDF5 file, or damaged)"));
  return File(std::move(f), label);
}

void File::fail(const std::string& what) const { throw std::runtime_error(with_detail(label_ + ": " + what)); }
void File::fail_write(const std::string& what) const { throw OutputError(with_detail(label_ + ": " + what)); }

void File::write_dataset(const std::string& name, Element element, const Shape& shape,
                         const void* data, const Filters& filters) {
  QuietErrors quiet;
  const auto dims = to_hsize(shape);
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  if (!space.valid()) fail("dataset '" + name + "': cannot make dataspace " + shape.text());

  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (filters.gzip_level > 0 || filters.checksum) {
    // About 1 MiB per chunk: large enough for speed, small enough that a
    // damaged chunk loses little. Zero-row arrays still need a chunk of 1.
    std::vector<hsize_t> chunk = dims;
    std::size_t row_elements = 1;
    for (std::size_t i = 1; i < dims.size(); ++i) row_elements *= dims[i];
    const std::size_t rows = (std::size_t{1} << 20) / (8 * std::max<std::size_t>(row_elements, 1));
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], std::max<std::size_t>(rows, 1)));
    for (std::size_t i = 1; i < chunk.size(); ++i) chunk[i] = std::max<hsize_t>(chunk[i], 1);
    if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0)
      fail("dataset '" + name + "': cannot set chunking");
    if (filters.checksum && H5Pset_fletcher32(dcpl.get()) < 0)
      fail("dataset '" + name + "': Fletcher-32 checksum unavailable");
    if (filters.gzip_level > 0) {
      if (!H5Zfilter_avail(H5Z_FILTER_DEFLATE)) fail("dataset '" + name + "': gzip unavailable in this HDF5");
      if (H5Pset_shuffle(dcpl.get()) < 0 || H5Pset_deflate(dcpl.get(), std::min(filters.gzip_level, 9)) < 0)
        fail("dataset '" + name + "': cannot set gzip");
    }
  }

  Handle set(H5Dcreate2(file_.get(), name.c_str(), file_type(element), space.get(), H5P_DEFAULT,
                        dcpl.get(), H5P_DEFAULT),
             H5Dclose);
  if (!set.valid()) fail_write("dataset '" + name + "': cannot create");
  if (shape.elements() > 0 &&
      H5Dwrite(set.get(), memory_type(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail_write("dataset '" + name + "': write failed");
  if (!set.close()) fail_write("dataset '" + name + "': close failed");
}

namespace {
template <class Write>
void write_scalar_attribute(hid_t file, const std::string& label, const std::string& name,
                            hid_t type, Write&& write) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(file, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || write(attr.get()) < 0)
    throw OutputError(with_detail(label + ": attribute '" + name + "': write failed"));
}

Handle variable_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}
}  // namespace

void File::write_attribute(const std::string& name, double value) {
  QuietErrors quiet;
  write_scalar_attribute(file_.get(), label_, name, H5T_IEEE_F64LE,
                         [&](hid_t a) { return H5Awrite(a, H5T_NATIVE_DOUBLE, &value); });
}

void File::write_attribute(const std::string& name, std::int64_t value) {
  QuietErrors quiet;
  write_scalar_attribute(file_.get(), label_, name, H5T_STD_I64LE,
                         [&](hid_t a) { return H5Awrite(a, H5T_NATIVE_INT64, &value); });
}

void File::write_attribute(const std::string& name, const std::string& value) {
  QuietErrors quiet;
  // Variable-length UTF-8: h5py returns it as a Python str.
  Handle type = variable_string_type();
  const char* text = value.c_str();
  write_scalar_attribute(file_.get(), label_, name, type.get(),
                         [&](hid_t a) { return H5Awrite(a, type.get(), &text); });
}

std::vector<DatasetInfo> File::datasets() const {
  QuietErrors quiet;
  std::vector<std::string> names;
  hsize_t index = 0;
  const herr_t rc = H5Literate(
      file_.get(), H5_INDEX_NAME, H5_ITER_INC, &index,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
      },
      &names);
  if (rc < 0) fail("cannot list datasets");
  std::vector<DatasetInfo> out;
  for (const auto& n : names) out.push_back(dataset_info(n));
  return out;
}

bool File::has_dataset(const std::string& name) const {
  QuietErrors quiet;
  const htri_t exists = H5Lexists(file_.get(), name.c_str(), H5P_DEFAULT);
  if (exists < 0) H5Eclear2(H5E_DEFAULT);
  return exists > 0;
}

DatasetInfo File::dataset_info(const std::string& name) const {
  QuietErrors quiet;
  if (!has_dataset(name)) fail("dataset '" + name + "' missing");
  Handle set(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail("'" + name + "' is not a readable dataset");
  Handle type(H5Dget_type(set.get()), H5Tclose);
  DatasetInfo info{name, Element::float64, {}};
  if (!type.valid() || !classify(type.get(), info.element))
    fail("dataset '" + name + "' has a type tumble does not store (want float64, int32 or int64)");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail("dataset '" + name + "': cannot read its shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  info.shape.dims.assign(dims.begin(), dims.end());
  // A damaged shape must not become an allocation: the data cannot exceed
  // what the file holds, times the most deflate compresses (1032:1, RFC
  // 1951's longest match per 2 bits; 1100 here). Found by
  // tests/fuzz/checkpoint_reader_fuzz (a dimension of 2^40 rows).
  hsize_t file_bytes = 0;
  if (H5Fget_filesize(file_.get(), &file_bytes) < 0) fail("cannot read the file's size");
  const long double element_bytes = info.element == Element::int32 ? 4.0L : 8.0L;
  const long double bytes = info.shape.elements_bound() * element_bytes;
  if (bytes > 1100.0L * static_cast<long double>(file_bytes))
    fail("dataset '" + name + "' has shape " + info.shape.text() + ", more than a file of " +
         std::to_string(file_bytes) + " bytes can hold (damaged?)");
  return info;
}

void File::read_dataset(const std::string& name, Element element, const Shape& shape, void* out) const {
  QuietErrors quiet;
  const DatasetInfo info = dataset_info(name);
  if (info.element != element)
    fail(std::string("dataset '") + name + "' is " + element_name(info.element) + ", expected " +
         element_name(element));
  if (info.shape.dims != shape.dims)
    fail("dataset '" + name + "' has shape " + info.shape.text() + ", expected " + shape.text());
  if (shape.elements() == 0) return;
  Handle set(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (H5Dread(set.get(), memory_type(element), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail("dataset '" + name + "': read failed (damaged data?)");
}

std::vector<std::string> File::attribute_names() const {
  QuietErrors quiet;
  std::vector<std::string> names;
  hsize_t index = 0;
  const herr_t rc = H5Aiterate2(
      file_.get(), H5_INDEX_NAME, H5_ITER_INC, &index,
      [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
      },
      &names);
  if (rc < 0) fail("cannot list attributes");
  return names;
}

bool File::has_attribute(const std::string& name) const {
  QuietErrors quiet;
  const htri_t exists = H5Aexists(file_.get(), name.c_str());
  if (exists < 0) H5Eclear2(H5E_DEFAULT);
  return exists > 0;
}

Handle File::open_attribute(const std::string& name) const {
  if (!has_attribute(name)) fail("attribute '" + name + "' missing");
  Handle attr(H5Aopen(file_.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail("attribute '" + name + "': cannot open");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute '" + name + "' is not a single value");
  return attr;
}

File::AttributeKind File::attribute_kind(const std::string& name) const {
  QuietErrors quiet;
  Handle attr = open_attribute(name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) == H5T_STRING) return AttributeKind::string;
  Element e;
  if (classify(type.get(), e) && e == Element::float64) return AttributeKind::float64;
  if (classify(type.get(), e) && e == Element::int64) return AttributeKind::int64;
  fail("attribute '" + name + "' has a type tumble does not store (want float64, int64 or string)");
}

double File::read_double_attribute(const std::string& name) const {
  QuietErrors quiet;
  if (attribute_kind(name) != AttributeKind::float64) fail("attribute '" + name + "' is not a float64");
  Handle attr = open_attribute(name);
  double v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("attribute '" + name + "': read failed");
  return v;
}

std::int64_t File::read_int64_attribute(const std::string& name) const {
  QuietErrors quiet;
  if (attribute_kind(name) != AttributeKind::int64) fail("attribute '" + name + "' is not an int64");
  Handle attr = open_attribute(name);
  std::int64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0) fail("attribute '" + name + "': read failed");
  return v;
}

std::string File::read_string_attribute(const std::string& name) const {
  QuietErrors quiet;
  Handle attr = open_attribute(name);
  Handle stored(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING) fail("attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(stored.get()) > 0) {
    Handle type = variable_string_type();
    char* text = nullptr;
    if (H5Aread(attr.get(), type.get(), &text) < 0) fail("attribute '" + name + "': read failed");
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  // Fixed-length strings come from other tools (h5py with numpy bytes).
  const std::size_t size = H5Tget_size(stored.get());
  std::string out(size, '\0');
  Handle type(H5Tcopy(stored.get()), H5Tclose);
  if (H5Aread(attr.get(), type.get(), out.data()) < 0) fail("attribute '" + name + "': read failed");
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

void File::close() {
  QuietErrors quiet;
  if (!file_.close()) throw std::runtime_error(label_ + ": closing the file failed (disk full?)");
  if (!seal_path_.empty()) seal_file(seal_path_);
}

}  // namespace tumble::io::hdf5
