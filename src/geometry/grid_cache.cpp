#include "geometry/grid_cache.hpp"

#include <climits>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/array_bundle.hpp"

namespace tumble::geometry {
namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ull;
constexpr std::uint64_t fnv_prime = 1099511628211ull;

// voxelise() refuses more nodes than this; a file claiming more is damaged.
constexpr std::uint64_t max_nodes = std::uint64_t{1} << 31;

std::size_t node_count(const GridShape& s) {
  std::uint64_t nodes = 1;
  for (int a = 0; a < 3; ++a) {
    if (s.n[a] < 2) return 0;
    nodes *= static_cast<std::uint64_t>(s.n[a]);
    if (nodes > max_nodes) return 0;
  }
  return static_cast<std::size_t>(nodes);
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
  const std::size_t nodes = node_count(g.shape);
  if (nodes == 0 || g.phi.size() != nodes || g.grad.size() != 3 * nodes)
    throw std::invalid_argument("grid cache " + path + ": the grid's arrays do not match its shape");
  const std::int64_t n[3] = {g.shape.n[0], g.shape.n[1], g.shape.n[2]};
  // The Fletcher-32 checksum of the bundle layer covers every array, so a
  // damaged byte in the data fails the read and the grid is rebuilt.
  io::write_bundle_with(path, io::BundleWriteOptions{0, true}, [&](io::BundleWriter& w) {
    w.attribute("format_version", std::int64_t{grid_cache_format_version});
    w.attribute("key_text", key_text);
    w.attribute("spacing", g.shape.spacing);
    w.array("origin", g.shape.origin, 1, 3);
    w.array("n", n, 1, 3);
    w.array("phi", g.phi.data(), nodes, 1);
    w.array("grad", g.grad.data(), nodes, 3);
  });
}

SdfGrid read_grid_file(const std::string& path, const std::string& key_text) {
  io::ArrayBundle b = io::read_bundle(path, "grid cache");
  const auto fail = [&](const std::string& what) { throw std::runtime_error(b.label + ": " + what); };
  if (b.int64_attributes.count("format_version") == 0)
    fail("no format_version attribute: not a grid cache file of this tumble");
  const std::int64_t version = b.int64_attribute("format_version");
  if (version != grid_cache_format_version)
    fail("format version " + std::to_string(version) + ", this tumble writes " +
         std::to_string(grid_cache_format_version));
  if (b.string_attribute("key_text") != key_text)
    fail("made from other parameters (its key text differs)");

  SdfGrid g;
  g.shape.spacing = b.double_attribute("spacing");
  const std::vector<double>& origin = b.doubles("origin", 1, 3);
  const std::vector<std::int64_t>& n = b.int64s("n", 1, 3);
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 2 || n[a] > INT_MAX) fail("node count " + std::to_string(n[a]) + " out of range");
    g.shape.origin[a] = origin[a];
    g.shape.n[a] = static_cast<int>(n[a]);
  }
  if (!(g.shape.spacing > 0.0)) fail("spacing is not positive");
  const std::size_t nodes = node_count(g.shape);
  if (nodes == 0) fail("more nodes than a grid may have");
  // Shape checks first, then take the arrays over without a copy.
  b.doubles("phi", nodes, 1);
  b.doubles("grad", nodes, 3);
  g.phi = std::move(b.double_arrays["phi"].values);
  g.grad = std::move(b.double_arrays["grad"].values);
  return g;
}

CachedGrid load_or_build_cached(const std::string& cache_dir, const std::string& canonical_params,
                                double spacing, const std::function<SdfGrid()>& build) {
  const std::string key_text = grid_key_text(canonical_params, spacing);
  const std::string key = grid_key(canonical_params, spacing);
  const std::string path = grid_cache_path(cache_dir, canonical_params, spacing);
  std::string rejected;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    // Any reason not to trust the file (damaged, truncated, foreign, older
    // format) means a rebuild that overwrites it; the reason is kept.
    try {
      SdfGrid loaded = read_grid_file(path, key_text);
      if (loaded.shape.spacing == spacing) {
        loaded.key = key;
        return {std::move(loaded), false, path, ""};
      }
      rejected = "grid cache " + path + ": stored spacing differs from the key's";
    } catch (const std::exception& e) {
      rejected = e.what();
    }
  }
  SdfGrid g = build();
  if (g.shape.spacing != spacing)
    throw std::runtime_error("grid cache: the build for " + path + " returned a grid of another spacing");
  g.key = key;
  // The cache only saves time: a folder that cannot be made or a file that
  // cannot be written (read-only home, full disk) leaves the grid built
  // and the run going, with the reason kept for the log.
  std::string not_saved;
  std::filesystem::create_directories(cache_dir, ec);
  if (ec) {
    not_saved = "cannot create the folder " + cache_dir + ": " + ec.message();
  } else {
    try {
      write_grid_file(g, path, key_text);
    } catch (const std::exception& e) {
      not_saved = e.what();
    }
  }
  return {std::move(g), true, path, rejected, not_saved};
}

SdfGrid load_or_build_grid(const std::string& cache_dir, const std::string& canonical_params,
                           double spacing, const std::function<SdfGrid()>& build) {
  return load_or_build_cached(cache_dir, canonical_params, spacing, build).grid;
}

}  // namespace tumble::geometry
