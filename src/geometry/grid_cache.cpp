#include "geometry/grid_cache.hpp"

#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace tumble::geometry {
namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ull;
constexpr std::uint64_t fnv_prime = 1099511628211ull;

std::uint64_t checksum(const SdfGrid& g) {
  std::uint64_t h = fnv_offset;
  for (const auto* v : {&g.phi, &g.grad})
    for (double x : *v) {
      std::uint64_t w;
      std::memcpy(&w, &x, sizeof w);
      h = (h ^ w) * fnv_prime;
    }
  return h;
}

// Closes an HDF5 identifier on scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { if (id_ >= 0) close_(id_); }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Silences HDF5's own error printing while a cache file is probed: a bad
// file is an expected event here, reported by returning nullopt.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

void check(herr_t status, const std::string& path, const char* what) {
  if (status < 0) throw std::runtime_error("cannot write grid cache " + path + ": " + what);
}

void write_attribute(hid_t file, const char* name, hid_t type, const void* data, hsize_t count,
                     const std::string& path) {
  Handle space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle attr(H5Acreate2(file, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) check(-1, path, name);
  check(H5Awrite(attr.get(), type, data), path, name);
}

void write_dataset(hid_t file, const char* name, const std::vector<hsize_t>& dims,
                   const std::vector<double>& data, const std::string& path) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle set(H5Dcreate2(file, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) check(-1, path, name);
  check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), path, name);
}

bool read_attribute(hid_t file, const char* name, hid_t type, void* data, hssize_t count) {
  if (H5Aexists(file, name) <= 0) return false;
  Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return false;
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (!space.ok() || H5Sget_simple_extent_npoints(space.get()) != count) return false;
  return H5Aread(attr.get(), type, data) >= 0;
}

bool read_string_attribute(hid_t file, const char* name, std::string& out) {
  if (H5Aexists(file, name) <= 0) return false;
  Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return false;
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.ok() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    return false;
  const std::size_t size = H5Tget_size(type.get());
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!mem.ok() || H5Tset_size(mem.get(), size) < 0) return false;
  std::vector<char> buf(size + 1, '\0');
  if (H5Aread(attr.get(), mem.get(), buf.data()) < 0) return false;
  out.assign(buf.data(), std::strlen(buf.data()));
  return true;
}

bool read_dataset(hid_t file, const char* name, const std::vector<hsize_t>& dims,
                  std::vector<double>& out) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return false;
  Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) return false;
  Handle space(H5Dget_space(set.get()), H5Sclose);
  if (!space.ok() || H5Sget_simple_extent_ndims(space.get()) != static_cast<int>(dims.size()))
    return false;
  std::vector<hsize_t> have(dims.size());
  H5Sget_simple_extent_dims(space.get(), have.data(), nullptr);
  if (have != dims) return false;
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  out.resize(total);
  return H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
}

std::vector<hsize_t> dims_of(const GridShape& s, int components) {
  std::vector<hsize_t> d{hsize_t(s.n[2]), hsize_t(s.n[1]), hsize_t(s.n[0])};
  if (components > 1) d.push_back(hsize_t(components));
  return d;
}

}  // namespace

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = fnv_offset;
  for (unsigned char c : text) h = (h ^ c) * fnv_prime;
  return h;
}

std::string grid_key_text(const std::string& canonical_params, double spacing) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "grid.spacing=%.17g\n", spacing);
  return "tumble sdf grid format " + std::to_string(grid_cache_format_version) + "\n" +
         canonical_params + buf;
}

std::string grid_key(const std::string& canonical_params, double spacing) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a64(grid_key_text(canonical_params, spacing))));
  return buf;
}

std::string grid_cache_path(const std::string& cache_dir, const std::string& canonical_params,
                            double spacing) {
  return (std::filesystem::path(cache_dir) / ("grid-" + grid_key(canonical_params, spacing) + ".h5"))
      .string();
}

void write_grid_file(const SdfGrid& g, const std::string& path, const std::string& key_text) {
  const std::uint64_t sum = checksum(g);
  io::write_via_temporary(path, [&](const std::string& tmp) {
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) check(-1, tmp, "cannot create the file");
    const int version = grid_cache_format_version;
    write_attribute(file.get(), "format_version", H5T_NATIVE_INT, &version, 1, tmp);
    {
      Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
      check(H5Tset_size(type.get(), key_text.size() + 1), tmp, "string type");
      write_attribute(file.get(), "key_text", type.get(), key_text.c_str(), 1, tmp);
    }
    write_attribute(file.get(), "origin", H5T_NATIVE_DOUBLE, g.shape.origin, 3, tmp);
    write_attribute(file.get(), "spacing", H5T_NATIVE_DOUBLE, &g.shape.spacing, 1, tmp);
    write_attribute(file.get(), "n", H5T_NATIVE_INT, g.shape.n, 3, tmp);
    write_attribute(file.get(), "checksum", H5T_NATIVE_UINT64, &sum, 1, tmp);
    write_dataset(file.get(), "phi", dims_of(g.shape, 1), g.phi, tmp);
    write_dataset(file.get(), "grad", dims_of(g.shape, 3), g.grad, tmp);
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), tmp, "flush");
  });
}

std::optional<SdfGrid> read_grid_file(const std::string& path, const std::string& key_text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  QuietHdf5 quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) return std::nullopt;
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return std::nullopt;
  int version = 0;
  std::string stored_key;
  if (!read_attribute(file.get(), "format_version", H5T_NATIVE_INT, &version, 1) ||
      version != grid_cache_format_version)
    return std::nullopt;
  if (!read_string_attribute(file.get(), "key_text", stored_key) || stored_key != key_text)
    return std::nullopt;
  SdfGrid g;
  std::uint64_t sum = 0;
  if (!read_attribute(file.get(), "origin", H5T_NATIVE_DOUBLE, g.shape.origin, 3) ||
      !read_attribute(file.get(), "spacing", H5T_NATIVE_DOUBLE, &g.shape.spacing, 1) ||
      !read_attribute(file.get(), "n", H5T_NATIVE_INT, g.shape.n, 3) ||
      !read_attribute(file.get(), "checksum", H5T_NATIVE_UINT64, &sum, 1))
    return std::nullopt;
  for (int a = 0; a < 3; ++a)
    if (g.shape.n[a] < 2) return std::nullopt;
  if (!(g.shape.spacing > 0.0)) return std::nullopt;
  if (!read_dataset(file.get(), "phi", dims_of(g.shape, 1), g.phi) ||
      !read_dataset(file.get(), "grad", dims_of(g.shape, 3), g.grad))
    return std::nullopt;
  if (checksum(g) != sum) return std::nullopt;
  return g;
}

CachedGrid load_or_build_cached(const std::string& cache_dir, const std::string& canonical_params,
                                double spacing, const std::function<SdfGrid()>& build) {
  const std::string key_text = grid_key_text(canonical_params, spacing);
  const std::string key = grid_key(canonical_params, spacing);
  const std::string path = grid_cache_path(cache_dir, canonical_params, spacing);
  if (auto loaded = read_grid_file(path, key_text); loaded && loaded->shape.spacing == spacing) {
    loaded->key = key;
    return {std::move(*loaded), false, path};
  }
  SdfGrid g = build();
  if (g.shape.spacing != spacing)
    throw std::runtime_error("grid cache: the build for " + path + " returned a grid of another spacing");
  g.key = key;
  std::error_code ec;
  std::filesystem::create_directories(cache_dir, ec);
  if (ec) throw std::runtime_error("cannot create grid cache directory " + cache_dir + ": " + ec.message());
  write_grid_file(g, path, key_text);
  return {std::move(g), true, path};
}

SdfGrid load_or_build_grid(const std::string& cache_dir, const std::string& canonical_params,
                           double spacing, const std::function<SdfGrid()>& build) {
  return load_or_build_cached(cache_dir, canonical_params, spacing, build).grid;
}

}  // namespace tumble::geometry
