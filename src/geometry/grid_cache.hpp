// geometry/grid_cache: voxelised grids kept on disk between runs, keyed by
// the exact geometry parameters and spacing. A file that is missing,
// unreadable, of another format version, made from other parameters or
// whose data fail the checksum is rebuilt, never used. The files are io
// array bundles (io/array_bundle), with the bundle layer's checksum.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "geometry/canonical_text.hpp"
#include "geometry/sdf_grid.hpp"

namespace tumble::geometry {

// Bump when the file layout or the meaning of the stored values changes.
// 1: own HDF5 layout, FNV-1a checksum attribute; 2: an io array bundle with
// Fletcher-32 checksums.
inline constexpr int grid_cache_format_version = 2;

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

// An array bundle (docs/output-files.md): float64 arrays phi [N, 1] and
// grad [N, 3] (N = nx ny nz nodes in GridShape order), origin [1, 3]; int64
// array n [1, 3]; attributes format_version (int64), key_text (string) and
// spacing (float64). Every array carries a Fletcher-32 checksum per chunk.
// Written atomically (io::write_bundle_with), without copying the grid.
void write_grid_file(const SdfGrid& g, const std::string& path, const std::string& key_text);
// Throws std::runtime_error naming the file ("grid cache <path>: ...") when it
// cannot be read, fails its checksum, is of another format version, does not
// match key_text or holds arrays that do not fit its shape.
SdfGrid read_grid_file(const std::string& path, const std::string& key_text);

struct CachedGrid {
  SdfGrid grid;
  bool built;            // false: loaded from the cache
  std::string path;      // the cache file
  std::string rejected;  // why an existing cache file was not used; empty if none
  std::string not_saved; // why a built grid could not be saved (no folder, no space): the run goes on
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
