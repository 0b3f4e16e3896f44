// Checkpoint bundles: what goes in comes out bit for bit, and every way a
// checkpoint can be wrong gives a message that names the file and the array.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>

#include <hdf5.h>

#include "io/array_bundle.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_file.hpp"
#include "io/snapshots.hpp"
#include "io_test_support.hpp"

using Catch::Matchers::Contains;
using namespace tumble::io;
using namespace tumble::io::testing;

namespace {

// Values that a conversion or a text round trip would change: signed zero,
// the smallest denormal, extremes, a NaN with a payload, infinities.
std::vector<double> awkward_doubles() {
  return {-0.0,
          0.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min() * 3,
          std::numeric_limits<double>::min(),
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          from_bits(0x7ff8000000000123ull),  // quiet NaN, payload 0x123
          0.1,
          1.0 / 3.0};
}

ArrayBundle sample_bundle() {
  ArrayBundle b;
  std::vector<double> d = awkward_doubles();  // 12 values = 4 rows x 3
  b.set_doubles("position", d, 3);
  b.set_doubles("radius", {1e-3, 2e-3, 3e-3, 4e-3}, 1);
  b.set_doubles("contact_history_spring", {}, 3);  // no contacts yet: 0 x 3
  b.set_int32s("species", {std::numeric_limits<std::int32_t>::min(), -1, 0,
                           std::numeric_limits<std::int32_t>::max()}, 1);
  b.set_int64s("contact_history_pairs",
               {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(),
                (std::int64_t{1} << 53) + 1, -((std::int64_t{1} << 53) + 1)},
               2);
  b.double_attributes["time"] = 0.1 * 3;
  b.double_attributes["negative_zero"] = -0.0;
  b.double_attributes["tiny"] = std::numeric_limits<double>::denorm_min();
  b.int64_attributes["step"] = (std::int64_t{1} << 62) + 7;
  b.string_attributes["case"] = "V-blender, 50 % fill, m\xc3\xa9lange";
  b.string_attributes["empty"] = "";
  return b;
}

void require_identical(const ArrayBundle& a, const ArrayBundle& b) {
  REQUIRE(a.double_arrays.size() == b.double_arrays.size());
  for (const auto& [name, t] : a.double_arrays) {
    INFO(name);
    REQUIRE(b.double_arrays.count(name));
    CHECK(b.double_arrays.at(name).cols == t.cols);
    CHECK(same_bits(b.double_arrays.at(name).values, t.values));
  }
  REQUIRE(a.int32_arrays.size() == b.int32_arrays.size());
  for (const auto& [name, t] : a.int32_arrays) {
    INFO(name);
    CHECK(b.int32_arrays.at(name).cols == t.cols);
    CHECK(b.int32_arrays.at(name).values == t.values);
  }
  REQUIRE(a.int64_arrays.size() == b.int64_arrays.size());
  for (const auto& [name, t] : a.int64_arrays) {
    INFO(name);
    CHECK(b.int64_arrays.at(name).cols == t.cols);
    CHECK(b.int64_arrays.at(name).values == t.values);
  }
  REQUIRE(a.double_attributes.size() == b.double_attributes.size());
  for (const auto& [name, v] : a.double_attributes) {
    INFO(name);
    CHECK(same_bits(b.double_attributes.at(name), v));
  }
  CHECK(a.int64_attributes == b.int64_attributes);
  CHECK(a.string_attributes == b.string_attributes);
}

}  // namespace

TEST_CASE("bundle round-trips every array and attribute bit for bit", "[io]") {
  const std::string dir = fresh_directory("bundle_roundtrip");
  const ArrayBundle written = sample_bundle();
  const std::string path = dir + "/checkpoint.h5";
  write_bundle(path, written);
  const ArrayBundle read = read_bundle(path);
  require_identical(written, read);
  CHECK(read.double_table("contact_history_spring", 3).rows() == 0);
  CHECK(read.label == "checkpoint " + path);
}

TEST_CASE("bundle round-trips bit for bit with gzip and checksums on", "[io]") {
  const std::string dir = fresh_directory("bundle_gzip");
  const ArrayBundle written = sample_bundle();
  write_bundle(dir + "/checkpoint.h5", written, BundleWriteOptions{6, true});
  require_identical(written, read_bundle(dir + "/checkpoint.h5"));
}

TEST_CASE("bundle accessors check the shape and name the file and array", "[io]") {
  const std::string dir = fresh_directory("bundle_accessors");
  const std::string path = dir + "/checkpoint.h5";
  write_bundle(path, sample_bundle());
  const ArrayBundle b = read_bundle(path);

  CHECK(b.doubles("position", 4, 3).size() == 12);
  CHECK(b.int64s("contact_history_pairs", 2, 2)[2] == (std::int64_t{1} << 53) + 1);
  REQUIRE_THROWS_WITH(b.doubles("velocity", 4, 3),
                      Contains("checkpoint " + path) && Contains("dataset 'velocity' missing"));
  REQUIRE_THROWS_WITH(b.doubles("position", 5, 3),
                      Contains(path) && Contains("'position' has shape 4x3, expected 5x3"));
  REQUIRE_THROWS_WITH(b.double_table("position", 2), Contains("'position' has shape 4x3, expected 2 columns"));
  REQUIRE_THROWS_WITH(b.int32s("position", 4, 3), Contains("'position' is not of type int32"));
  REQUIRE_THROWS_WITH(b.int64_attribute("revolutions"), Contains(path) && Contains("'revolutions' missing"));
}

TEST_CASE("bundle setters reject a size that is not a whole number of rows", "[io]") {
  ArrayBundle b;
  REQUIRE_THROWS_WITH(b.set_doubles("velocity", {1, 2, 3, 4}, 3),
                      Contains("'velocity' has 4 values, not a multiple of 3 columns"));
  b.set_doubles("radius", {1, 2}, 1);
  REQUIRE_THROWS_WITH(b.set_int32s("radius", {1, 2}, 1), Contains("'radius' already exists with another type"));
}

TEST_CASE("reading a missing checkpoint names the file", "[io]") {
  const std::string dir = fresh_directory("bundle_missing");
  REQUIRE_THROWS_WITH(read_bundle(dir + "/nope.h5"), Contains("checkpoint " + dir + "/nope.h5: cannot open"));
}

TEST_CASE("reading a file of garbage bytes fails with cannot open", "[io]") {
  const std::string dir = fresh_directory("bundle_garbage");
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 251);
  write_bytes(dir + "/checkpoint.h5", garbage);
  REQUIRE_THROWS_WITH(read_bundle(dir + "/checkpoint.h5"),
                      Contains("checkpoint " + dir + "/checkpoint.h5: cannot open"));
}

TEST_CASE("reading a truncated checkpoint fails instead of returning partial data", "[io]") {
  const std::string dir = fresh_directory("bundle_truncated");
  const std::string path = dir + "/checkpoint.h5";
  ArrayBundle b;
  b.set_doubles("position", std::vector<double>(3000, 0.5), 3);
  write_bundle(path, b);
  const std::string whole = file_bytes(path);
  write_bytes(path, whole.substr(0, whole.size() / 2));
  // The seal (io/file_seal) sees the missing half before HDF5 does.
  REQUIRE_THROWS_WITH(read_bundle(path), Contains("checkpoint " + path) && Contains("truncated"));
}

TEST_CASE("a checksummed checkpoint with a damaged byte fails to read, naming the dataset", "[io]") {
  const std::string dir = fresh_directory("bundle_damaged");
  const std::string path = dir + "/checkpoint.h5";
  ArrayBundle b;
  std::vector<double> v(300);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + static_cast<double>(i) * 0.25;  // 1.25 is unique
  b.set_doubles("velocity", v, 3);
  write_bundle(path, b, BundleWriteOptions{0, true});

  std::string bytes = file_bytes(path);
  const double marker = 1.25;
  const auto at = bytes.find(std::string(reinterpret_cast<const char*>(&marker), sizeof marker));
  REQUIRE(at != std::string::npos);
  bytes[at + 3] = static_cast<char>(bytes[at + 3] ^ 0x10);
  write_bytes(path, bytes);
  REQUIRE_THROWS_WITH(read_bundle(path), Contains(path) && Contains("does not match its checksum"));
  // Resealed, as a tool that rewrote the file would: the chunk's own
  // checksum still catches the damage.
  seal_file(path);
  REQUIRE_THROWS_WITH(read_bundle(path), Contains(path) && Contains("dataset 'velocity': read failed") &&
                                              Contains("Fletcher32"));
}

TEST_CASE("a sealed bundle with any byte changed, cut or added is refused before HDF5 reads it", "[io]") {
  const std::string dir = fresh_directory("bundle_sealed");
  const std::string path = dir + "/checkpoint.h5";
  write_bundle(path, sample_bundle());
  const std::string whole = file_bytes(path);
  REQUIRE(whole.compare(0, 21, "tumble sealed hdf5 1\n") == 0);
  CHECK(check_seal(path, "checkpoint") == SealState::sealed);
  (void)read_bundle(path);
  // Every byte of the seal itself, and every 61st byte of the rest. The
  // seal's text ends with the newline after its length; only the zero
  // padding after it promises nothing.
  const std::size_t text_end = whole.find('\n', whole.find("bytes ")) + 1;
  REQUIRE(text_end < seal_block_bytes);
  int refused = 0, tried = 0;
  for (std::size_t k = 0; k < whole.size(); k += (k < seal_block_bytes ? 1 : 61)) {
    std::string bytes = whole;
    bytes[k] = static_cast<char>(bytes[k] ^ 0x04);
    write_bytes(path, bytes);
    ++tried;
    try {
      (void)read_bundle(path);
      // Only a flip in the seal's zero padding changes nothing it promises.
      CHECK(k >= text_end);
      CHECK(k < seal_block_bytes);
    } catch (const std::runtime_error& e) {
      ++refused;
      CHECK_THAT(e.what(), Contains("checkpoint " + path));
    }
  }
  CHECK(refused == tried - static_cast<int>(seal_block_bytes - text_end));
  write_bytes(path, whole.substr(0, whole.size() - 1));
  CHECK_THROWS_WITH(read_bundle(path), Contains("truncated or damaged"));
  write_bytes(path, whole + "x");
  CHECK_THROWS_WITH(read_bundle(path), Contains("truncated or damaged"));
}

TEST_CASE("an HDF5 file without a seal (an older checkpoint) is still read", "[io]") {
  const std::string dir = fresh_directory("bundle_unsealed");
  const std::string path = dir + "/old.h5";
  {
    hdf5::File f = hdf5::File::create(path, "old", /*sealed=*/false);
    const double v[6] = {1, 2, 3, 4, 5, 6};
    f.write_dataset("x", hdf5::Element::float64, hdf5::Shape{{2, 3}}, v);
    f.write_attribute("time", 0.5);
    f.close();
  }
  CHECK(check_seal(path, "old") == SealState::unsealed);
  const ArrayBundle b = read_bundle(path);
  CHECK(b.doubles("x", 2, 3) == std::vector<double>{1, 2, 3, 4, 5, 6});
  CHECK(b.double_attribute("time") == 0.5);
}

TEST_CASE("no HDF5 object stays open after reads and writes, failed ones included", "[io]") {
  const std::string dir = fresh_directory("bundle_handles");
  const std::string path = dir + "/checkpoint.h5";
  write_bundle(path, sample_bundle(), BundleWriteOptions{1, true});
  (void)read_bundle(path);
  CHECK_THROWS(read_bundle(path).doubles("position", 1, 1));
  ArrayBundle bad;
  bad.set_doubles("a", {1, 2, 3}, 3);
  bad.double_arrays["b"] = Table<double>{{1, 2}, 3};
  CHECK_THROWS(write_bundle(path, bad));
  write_bytes(dir + "/garbage.h5", std::string(1000, 'x'));
  CHECK_THROWS(read_bundle(dir + "/garbage.h5"));
  CHECK_THROWS(read_snapshot(path));
  CHECK(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);
}
