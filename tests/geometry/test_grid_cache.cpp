// The grid cache: keys, round trips, and what happens to bad files.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "geometry/grid_cache.hpp"
#include "geometry_fixtures.hpp"
#include "io/file_seal.hpp"

using Catch::Matchers::Contains;
using namespace tumble::geometry;
using namespace tumble::geometry::testing;

namespace {

constexpr double spacing = 4e-3;  // coarse: these tests are about files, not accuracy

SdfGrid build_baffle(const BaffleParams& b, int& calls) {
  ++calls;
  return voxelise(*make_baffle(b), baffle_bounds(b), spacing, 2 * spacing);
}

bool identical(const SdfGrid& a, const SdfGrid& b) {
  for (int i = 0; i < 3; ++i)
    if (a.shape.origin[i] != b.shape.origin[i] || a.shape.n[i] != b.shape.n[i]) return false;
  return a.shape.spacing == b.shape.spacing && a.phi == b.phi && a.grad == b.grad;
}

void overwrite_middle(const std::string& path) {
  const auto size = std::filesystem::file_size(path);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(size / 2));
  const std::string junk(64, '\xab');
  f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
}

// A file in the layout of grid cache format 1 (before the cache moved onto the
// io bundles): int32 format_version, a 3-element origin attribute and a 3-D
// phi dataset. Written with the HDF5 C API, as format 1 was.
void write_format_1_file(const std::string& path) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(file >= 0);
  const int version = 1;
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t va = H5Acreate2(file, "format_version", H5T_NATIVE_INT, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(va, H5T_NATIVE_INT, &version);
  H5Aclose(va);
  const hsize_t three = 3;
  const hid_t vector = H5Screate_simple(1, &three, nullptr);
  const double origin[3] = {0, 0, 0};
  const hid_t oa = H5Acreate2(file, "origin", H5T_NATIVE_DOUBLE, vector, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(oa, H5T_NATIVE_DOUBLE, origin);
  H5Aclose(oa);
  const hsize_t dims[3] = {2, 2, 2};
  const hid_t cube = H5Screate_simple(3, dims, nullptr);
  const std::vector<double> phi(8, 1.0);
  const hid_t set = H5Dcreate2(file, "phi", H5T_IEEE_F64LE, cube, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, phi.data());
  H5Dclose(set);
  H5Sclose(cube);
  H5Sclose(vector);
  H5Sclose(scalar);
  REQUIRE(H5Fclose(file) >= 0);
}

}  // namespace

TEST_CASE("FNV-1a 64 matches its published test vectors", "[geometry]") {
  // Fowler/Noll/Vo reference values: "" -> offset basis, "a" -> af63dc4c8601ec8c.
  CHECK(fnv1a64("") == 14695981039346656037ull);
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull);
}

TEST_CASE("canonical text and key change with every parameter and the spacing", "[geometry]") {
  const BaffleParams b;
  const std::string base = canonical_text(ToteParams{}, b);
  CHECK(base == canonical_text(ToteParams{}, b));  // deterministic
  CHECK(base.find("baffle.blade_length=0.20000000000000001") != std::string::npos);  // %.17g
  BaffleParams longer = b;
  longer.blade_length = 0.2 + 1e-12;
  ToteParams taller;
  taller.bin_height = 0.156;
  const std::string k = grid_key(base, 1e-3);
  CHECK(k.size() == 16);
  CHECK(k != grid_key(canonical_text(ToteParams{}, longer), 1e-3));
  CHECK(k != grid_key(canonical_text(taller, b), 1e-3));
  CHECK(k != grid_key(canonical_text(ToteParams{}, std::nullopt), 1e-3));
  CHECK(k != grid_key(base, 1.0000000001e-3));
}

TEST_CASE("grid cache builds once, then loads identical values", "[geometry]") {
  const std::string dir = scratch_dir("cache-roundtrip") + "/not-yet-there";
  const BaffleParams b;
  int calls = 0;
  const auto build = [&] { return build_baffle(b, calls); };
  const CachedGrid first = load_or_build_cached(dir, canonical_text(b), spacing, build);
  CHECK(first.built);
  CHECK(std::filesystem::exists(first.path));
  const CachedGrid second = load_or_build_cached(dir, canonical_text(b), spacing, build);
  CHECK_FALSE(second.built);
  CHECK(calls == 1);
  CHECK(identical(first.grid, second.grid));
  CHECK(second.grid.key == first.grid.key);
  CHECK(second.path == first.path);

  BaffleParams other = b;
  other.blade_length = 0.15;
  int other_calls = 0;
  const CachedGrid third =
      load_or_build_cached(dir, canonical_text(other), spacing, [&] { return build_baffle(other, other_calls); });
  CHECK(third.built);
  CHECK(third.path != first.path);
  CHECK(third.grid.key != first.grid.key);
}

TEST_CASE("a corrupted, truncated or foreign cache file is rebuilt, never used", "[geometry]") {
  const std::string dir = scratch_dir("cache-corrupt");
  const BaffleParams b;
  const std::string text = canonical_text(b);
  int calls = 0;
  const auto build = [&] { return build_baffle(b, calls); };
  const SdfGrid reference = load_or_build_grid(dir, text, spacing, build);
  const std::string path = grid_cache_path(dir, text, spacing);

  const std::string label = "grid cache " + path;

  overwrite_middle(path);  // inside the data: caught by the whole-file seal (io/file_seal)
  CachedGrid again = load_or_build_cached(dir, text, spacing, build);
  CHECK(again.built);
  CHECK_THAT(again.rejected, Contains(label) && Contains("does not match its checksum"));
  CHECK(identical(again.grid, reference));
  overwrite_middle(path);  // and resealed, as a tool would: by the Fletcher-32 checksum of the chunk
  tumble::io::seal_file(path);
  again = load_or_build_cached(dir, text, spacing, build);
  CHECK(again.built);
  CHECK_THAT(again.rejected, Contains(label) && Contains("Fletcher32"));
  CHECK(identical(again.grid, reference));
  const CachedGrid reloaded = load_or_build_cached(dir, text, spacing, build);
  CHECK_FALSE(reloaded.built);  // the rewrite is good
  CHECK(reloaded.rejected.empty());

  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 3);
  again = load_or_build_cached(dir, text, spacing, build);
  CHECK(again.built);
  CHECK_THAT(again.rejected, Contains(label) && Contains("truncated or damaged"));
  CHECK(identical(again.grid, reference));

  // Same file name, other parameters inside (as after a hash collision).
  write_grid_file(reference, path, "something else");
  again = load_or_build_cached(dir, text, spacing, build);
  CHECK(again.built);
  CHECK_THAT(again.rejected, Contains(label + ": made from other parameters"));
  CHECK(identical(again.grid, reference));

  { std::ofstream(path, std::ios::trunc) << "not hdf5"; }
  again = load_or_build_cached(dir, text, spacing, build);
  CHECK(again.built);
  CHECK_THAT(again.rejected, Contains(label + ": cannot open (not an HDF5 file"));
  CHECK(calls == 6);
}

TEST_CASE("a grid cache file of an older format is rebuilt, and read_grid_file says why", "[geometry]") {
  const std::string dir = scratch_dir("cache-old-format");
  const BaffleParams b;
  const std::string text = canonical_text(b);
  const std::string path = grid_cache_path(dir, text, spacing);
  int calls = 0;
  write_format_1_file(path);
  const CachedGrid rebuilt = load_or_build_cached(dir, text, spacing, [&] { return build_baffle(b, calls); });
  CHECK(rebuilt.built);
  CHECK(calls == 1);
  CHECK_THAT(rebuilt.rejected, Contains("grid cache " + path));
  CHECK_FALSE(load_or_build_cached(dir, text, spacing, [&] { return build_baffle(b, calls); }).built);
  CHECK(calls == 1);

  // Read directly, each mismatch is an error naming the file.
  const std::string key_text = grid_key_text(text, spacing);
  CHECK(identical(read_grid_file(path, key_text), rebuilt.grid));
  CHECK_THROWS_WITH(read_grid_file(path, key_text + "x"),
                    Contains("grid cache " + path + ": made from other parameters"));
  CHECK_THROWS_WITH(read_grid_file(dir + "/missing.h5", key_text), Contains("cannot open: no such file"));
  SdfGrid torn = rebuilt.grid;
  torn.phi.pop_back();
  CHECK_THROWS_AS(write_grid_file(torn, dir + "/torn.h5", key_text), std::invalid_argument);
  CHECK_FALSE(std::filesystem::exists(dir + "/torn.h5"));
}

TEST_CASE("a cache folder that cannot be made leaves the grid built and says why", "[geometry]") {
  // The cache only saves time: a run whose cache folder cannot be created
  // (a read-only home, a file where the folder should be) goes on.
  const std::string dir = scratch_dir("cache-unwritable");
  const std::string blocker = dir + "/file";
  { std::ofstream(blocker) << "a file, not a folder"; }
  const BaffleParams b;
  int calls = 0;
  const CachedGrid g = load_or_build_cached(blocker + "/cache", canonical_text(b), spacing, [&] { return build_baffle(b, calls); });
  CHECK(g.built);
  CHECK(calls == 1);
  CHECK_THAT(g.not_saved, Contains("cannot create the folder " + blocker + "/cache"));
  CHECK(identical(g.grid, load_or_build_grid(dir, canonical_text(b), spacing, [&] { return build_baffle(b, calls); })));
}
