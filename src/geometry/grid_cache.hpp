// geometry/grid_cache: voxelised grids kept on disk between runs, keyed by
// the exact geometry parameters and spacing. A file that is missing,
// unreadable, of another format version, made from other parameters or
// whose data fail the checksum is rebuilt, never used.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "geometry/canonical_text.hpp"
#include "geometry/sdf_grid.hpp"

namespace tumble::geometry {

// Bump when the file layout or the meaning of the stored values changes.
inline constexpr int grid_cache_format_version = 1;

// FNV-1a, 64 bit (Fowler, Noll, Vo; offset 14695981039346656037, prime
// 1099511628211): stable across platforms and runs.
std::uint64_t fnv1a64(const std::string& text);

// The text the key hashes: format version, canonical_params, spacing.
std::string grid_key_text(const std::string& canonical_params, double spacing);
// 16 hex digits of fnv1a64(grid_key_text(...)).
std::string grid_key(const std::string& canonical_params, double spacing);
// <cache_dir>/grid-<key>.h5
std::string grid_cache_path(const std::string& cache_dir, const std::string& canonical_params,
                            double spacing);

// HDF5 file: datasets phi [nz][ny][nx] and grad [nz][ny][nx][3]; root
// attributes format_version, key_text, origin, spacing, n and checksum
// (FNV-1a over the 64-bit words of phi then grad). Written through
// io::write_via_temporary, so a crash leaves no torn file.
void write_grid_file(const SdfGrid& g, const std::string& path, const std::string& key_text);
// nullopt when the file is missing, unreadable or does not match key_text or
// its checksum.
std::optional<SdfGrid> read_grid_file(const std::string& path, const std::string& key_text);

struct CachedGrid {
  SdfGrid grid;
  bool built;        // false: loaded from the cache
  std::string path;  // the cache file
};

// Loads the grid for (canonical_params, spacing) from cache_dir (created if
// missing), or calls build(), stores its result and returns it. build() must
// return a grid of that spacing. Throws std::runtime_error naming the path
// if the directory or file cannot be written.
CachedGrid load_or_build_cached(const std::string& cache_dir, const std::string& canonical_params,
                                double spacing, const std::function<SdfGrid()>& build);

SdfGrid load_or_build_grid(const std::string& cache_dir, const std::string& canonical_params,
                           double spacing, const std::function<SdfGrid()>& build);

}  // namespace tumble::geometry
