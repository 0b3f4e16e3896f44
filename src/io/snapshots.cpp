#include "io/snapshots.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/xdmf.hpp"

namespace tumble::io {
namespace fs = std::filesystem;
namespace {

// The species and id arrays are written from the caller's vectors without a
// copy, so their element types must be the stored ones.
static_assert(sizeof(int) == 4, "species is stored as int32");
static_assert(sizeof(long long) == 8, "id is stored as int64");

constexpr const char* format_tag = "tumble snapshot 1";

hdf5::Shape vectors(std::size_t n) { return {{n, 3}}; }
hdf5::Shape scalars(std::size_t n) { return {{n}}; }

template <class T>
void check_size(const std::string& path, const char* field, const std::vector<T>& v, std::size_t expected) {
  if (v.size() != expected)
    throw std::runtime_error("snapshot " + path + ": field '" + field + "' has " + std::to_string(v.size()) +
                             " values, expected " + std::to_string(expected));
}

std::string frame_file(const std::string& basename, std::size_t index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06zu", index);
  return basename + "_" + digits + ".h5";
}

// Index of "<basename>_<digits>.h5", or false for any other name (including
// the ".h5.tmp-<pid>" left by a crash mid-write).
bool frame_index(const std::string& name, const std::string& basename, std::size_t& index) {
  const std::string prefix = basename + "_", suffix = ".h5";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() < 6 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  index = std::stoull(digits);
  return true;
}

struct Found {
  std::size_t index;
  std::string name;
};

std::vector<Found> find_frames(const std::string& directory, const std::string& basename) {
  std::vector<Found> found;
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return found;
  for (const auto& entry : fs::directory_iterator(directory)) {
    std::size_t index = 0;
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && frame_index(name, basename, index)) found.push_back({index, name});
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.index < b.index; });
  return found;
}

std::string label_of(const std::string& path) { return "snapshot " + path; }

void check_format(const hdf5::File& f) {
  if (!f.has_attribute("format") || f.read_string_attribute("format") != format_tag)
    throw std::runtime_error(f.label() + ": not a tumble snapshot (attribute 'format' is not \"" +
                             format_tag + "\")");
}

}  // namespace

void write_snapshot(const std::string& path, const SnapshotFrame& s) {
  check_size(path, "position", s.position, 3 * s.n);
  check_size(path, "position_body", s.position_body, 3 * s.n);
  check_size(path, "velocity", s.velocity, 3 * s.n);
  check_size(path, "angular_velocity", s.angular_velocity, 3 * s.n);
  check_size(path, "radius", s.radius, s.n);
  check_size(path, "species", s.species, s.n);
  check_size(path, "id", s.id, s.n);
  write_via_temporary(path, [&](const std::string& tmp) {
    hdf5::File f = hdf5::File::create(tmp, label_of(path));
    f.write_dataset("position", hdf5::Element::float64, vectors(s.n), s.position.data());
    f.write_dataset("position_body", hdf5::Element::float64, vectors(s.n), s.position_body.data());
    f.write_dataset("velocity", hdf5::Element::float64, vectors(s.n), s.velocity.data());
    f.write_dataset("angular_velocity", hdf5::Element::float64, vectors(s.n), s.angular_velocity.data());
    f.write_dataset("radius", hdf5::Element::float64, scalars(s.n), s.radius.data());
    f.write_dataset("species", hdf5::Element::int32, scalars(s.n), s.species.data());
    f.write_dataset("id", hdf5::Element::int64, scalars(s.n), s.id.data());
    f.write_attribute("time", s.time);
    f.write_attribute("revolutions", s.revolutions);
    f.write_attribute("step", static_cast<std::int64_t>(s.step));
    f.write_attribute("n", static_cast<std::int64_t>(s.n));
    f.write_attribute("format", std::string(format_tag));
    f.close();
  });
}

SnapshotFrame read_snapshot(const std::string& path) {
  const hdf5::File f = hdf5::File::open_read(path, label_of(path));
  check_format(f);
  SnapshotFrame s;
  s.time = f.read_double_attribute("time");
  s.revolutions = f.read_double_attribute("revolutions");
  s.step = static_cast<long>(f.read_int64_attribute("step"));
  const std::int64_t n = f.read_int64_attribute("n");
  if (n < 0) throw std::runtime_error(f.label() + ": attribute 'n' is negative");
  s.n = static_cast<std::size_t>(n);
  auto read = [&](const char* name, hdf5::Element e, const hdf5::Shape& shape, auto& out) {
    out.resize(shape.elements());
    f.read_dataset(name, e, shape, out.data());
  };
  read("position", hdf5::Element::float64, vectors(s.n), s.position);
  read("position_body", hdf5::Element::float64, vectors(s.n), s.position_body);
  read("velocity", hdf5::Element::float64, vectors(s.n), s.velocity);
  read("angular_velocity", hdf5::Element::float64, vectors(s.n), s.angular_velocity);
  read("radius", hdf5::Element::float64, scalars(s.n), s.radius);
  read("species", hdf5::Element::int32, scalars(s.n), s.species);
  read("id", hdf5::Element::int64, scalars(s.n), s.id);
  return s;
}

std::vector<std::string> list_snapshot_frames(const std::string& directory, const std::string& basename) {
  std::vector<std::string> paths;
  for (const Found& f : find_frames(directory, basename)) paths.push_back((fs::path(directory) / f.name).string());
  return paths;
}

SnapshotSeries::SnapshotSeries(std::string directory, std::string basename)
    : directory_(std::move(directory)), basename_(std::move(basename)) {
  const auto existing = find_frames(directory_, basename_);
  if (!existing.empty())
    throw std::runtime_error("snapshot series " + xdmf_path() + ": directory already holds " +
                             std::to_string(existing.size()) +
                             " frames; continue them (restart) or remove them first");
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw std::runtime_error("snapshot series: cannot create directory " + directory_ + ": " + ec.message());
}

SnapshotSeries::SnapshotSeries(Continue, std::string directory, std::string basename)
    : directory_(std::move(directory)), basename_(std::move(basename)) {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw std::runtime_error("snapshot series: cannot create directory " + directory_ + ": " + ec.message());
}

SnapshotSeries SnapshotSeries::reopen(std::string directory, std::string basename, long restart_step) {
  SnapshotSeries series(Continue{}, std::move(directory), std::move(basename));
  std::vector<std::string> stale;
  for (const Found& found : find_frames(series.directory_, series.basename_)) {
    const std::string path = (fs::path(series.directory_) / found.name).string();
    // Only the attributes: reopening a long series must not read every array.
    const hdf5::File f = hdf5::File::open_read(path, label_of(path));
    check_format(f);
    const long step = static_cast<long>(f.read_int64_attribute("step"));
    if (step > restart_step) {
      stale.push_back(path);
      continue;
    }
    series.entries_.push_back({found.index, found.name, f.read_double_attribute("time"), step,
                               static_cast<std::size_t>(f.read_int64_attribute("n"))});
    series.next_index_ = found.index + 1;
  }
  // The .xdmf first, so that a crash between the two steps leaves only
  // unlisted files, which the next reopen removes again.
  series.write_xdmf();
  for (const std::string& path : stale) std::remove(path.c_str());
  return series;
}

void SnapshotSeries::remove(const std::string& directory, const std::string& basename) {
  for (const std::string& path : list_snapshot_frames(directory, basename)) std::remove(path.c_str());
  std::remove((fs::path(directory) / (basename + ".xdmf")).string().c_str());
}

std::string SnapshotSeries::append(const SnapshotFrame& frame) {
  const std::string name = frame_file(basename_, next_index_);
  const std::string path = (fs::path(directory_) / name).string();
  write_snapshot(path, frame);
  entries_.push_back({next_index_, name, frame.time, frame.step, frame.n});
  ++next_index_;
  write_xdmf();
  return path;
}

std::vector<std::string> SnapshotSeries::frame_paths() const {
  std::vector<std::string> paths;
  for (const Entry& e : entries_) paths.push_back((fs::path(directory_) / e.file).string());
  return paths;
}

std::string SnapshotSeries::xdmf_path() const { return (fs::path(directory_) / (basename_ + ".xdmf")).string(); }

void SnapshotSeries::write_xdmf() const {
  std::vector<XdmfFrame> frames;
  for (const Entry& e : entries_) frames.push_back({e.file, e.time, e.n});
  write_file_atomically(xdmf_path(), xdmf_text(basename_, frames));
}

}  // namespace tumble::io
