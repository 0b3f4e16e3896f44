#include "io/snapshots.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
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
// The explicit connectivity of the Polyvertex grid (0 .. n-1); frames written
// before it existed lack it and are listed without one (xdmf.cpp).
constexpr const char* kVertexCells = "vertex_cells";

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

// The surfaces a frame file holds: every surface_<name>_points dataset.
std::vector<std::string> surface_names_in(const hdf5::File& f) {
  std::vector<std::string> names;
  const std::string prefix = "surface_", suffix = "_points";
  for (const hdf5::DatasetInfo& d : f.datasets()) {
    const std::string& n = d.name;
    if (n.size() > prefix.size() + suffix.size() && n.rfind(prefix, 0) == 0 &&
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(n.substr(prefix.size(), n.size() - prefix.size() - suffix.size()));
  }
  return names;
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
  if (s.has_pose) {
    check_size(path, "rotation_matrix", s.rotation_matrix, 9);
    check_size(path, "rotation_axis", s.rotation_axis, 3);
    check_size(path, "rotation_centre", s.rotation_centre, 3);
  }
  for (const SnapshotSurface& m : s.surfaces) {
    if (m.name.empty() || !std::all_of(m.name.begin(), m.name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }))
      throw std::runtime_error("snapshot " + path + ": surface name '" + m.name + "' must be letters, digits and '_'");
    if (m.points.size() % 3 != 0 || m.triangles.size() % 3 != 0)
      throw std::runtime_error("snapshot " + path + ": surface '" + m.name + "' points or triangles not in threes");
    for (int t : m.triangles)
      if (t < 0 || static_cast<std::size_t>(t) >= m.points.size() / 3)
        throw std::runtime_error("snapshot " + path + ": surface '" + m.name + "' has a triangle corner out of range");
  }
  write_via_temporary(path, [&](const std::string& tmp) {
    hdf5::File f = hdf5::File::create(tmp, label_of(path));
    if (s.has_pose) {
      f.write_dataset("rotation_matrix", hdf5::Element::float64, {{3, 3}}, s.rotation_matrix.data());
      f.write_dataset("rotation_axis", hdf5::Element::float64, {{3}}, s.rotation_axis.data());
      f.write_dataset("rotation_centre", hdf5::Element::float64, {{3}}, s.rotation_centre.data());
      f.write_attribute("rotation_angle", s.rotation_angle);
    }
    for (const SnapshotSurface& m : s.surfaces) {
      f.write_dataset("surface_" + m.name + "_points", hdf5::Element::float64, vectors(m.points.size() / 3),
                      m.points.data());
      f.write_dataset("surface_" + m.name + "_triangles", hdf5::Element::int32, vectors(m.triangles.size() / 3),
                      m.triangles.data());
    }
    f.write_dataset("position", hdf5::Element::float64, vectors(s.n), s.position.data());
    f.write_dataset("position_body", hdf5::Element::float64, vectors(s.n), s.position_body.data());
    f.write_dataset("velocity", hdf5::Element::float64, vectors(s.n), s.velocity.data());
    f.write_dataset("angular_velocity", hdf5::Element::float64, vectors(s.n), s.angular_velocity.data());
    f.write_dataset("radius", hdf5::Element::float64, scalars(s.n), s.radius.data());
    f.write_dataset("species", hdf5::Element::int32, scalars(s.n), s.species.data());
    f.write_dataset("id", hdf5::Element::int64, scalars(s.n), s.id.data());
    // Each particle its own vertex cell, listed explicitly: ParaView's Xdmf3
    // readers make no cells of a Polyvertex topology without connectivity
    // (its legacy XDMF reader does), so Points and Point Gaussian drew nothing.
    if (s.n > static_cast<std::size_t>(INT32_MAX))
      throw std::runtime_error("snapshot " + path + ": more than 2^31 particles do not fit int32 vertex cells");
    std::vector<std::int32_t> cells(s.n);
    for (std::size_t i = 0; i < s.n; ++i) cells[i] = static_cast<std::int32_t>(i);
    f.write_dataset(kVertexCells, hdf5::Element::int32, scalars(s.n), cells.data());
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
  if (f.has_dataset("rotation_matrix")) {
    s.has_pose = true;
    read("rotation_matrix", hdf5::Element::float64, hdf5::Shape{{3, 3}}, s.rotation_matrix);
    read("rotation_axis", hdf5::Element::float64, hdf5::Shape{{3}}, s.rotation_axis);
    read("rotation_centre", hdf5::Element::float64, hdf5::Shape{{3}}, s.rotation_centre);
    s.rotation_angle = f.read_double_attribute("rotation_angle");
  }
  for (const std::string& name : surface_names_in(f)) {
    SnapshotSurface m;
    m.name = name;
    const hdf5::Shape pts = f.dataset_info("surface_" + name + "_points").shape;
    const hdf5::Shape tri = f.dataset_info("surface_" + name + "_triangles").shape;
    read(("surface_" + name + "_points").c_str(), hdf5::Element::float64, pts, m.points);
    read(("surface_" + name + "_triangles").c_str(), hdf5::Element::int32, tri, m.triangles);
    s.surfaces.push_back(std::move(m));
  }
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
    std::vector<SurfaceSize> sizes;
    for (const std::string& name : surface_names_in(f))
      sizes.push_back({name, f.dataset_info("surface_" + name + "_points").shape.dims.at(0),
                       f.dataset_info("surface_" + name + "_triangles").shape.dims.at(0)});
    series.add_entry(found.index, found.name, f.read_double_attribute("time"), step,
                     static_cast<std::size_t>(f.read_int64_attribute("n")), f.has_dataset(kVertexCells), sizes);
    series.next_index_ = found.index + 1;
  }
  // The .xdmf first, so that a crash between the two steps leaves only
  // unlisted files, which the next reopen removes again.
  series.write_xdmf();
  for (const std::string& path : stale) std::remove(path.c_str());
  return series;
}

void SnapshotSeries::remove(const std::string& directory, const std::string& basename) {
  std::vector<std::string> surfaces;
  for (const std::string& path : list_snapshot_frames(directory, basename)) {
    try {
      const hdf5::File f = hdf5::File::open_read(path, label_of(path));
      for (const std::string& name : surface_names_in(f))
        if (std::find(surfaces.begin(), surfaces.end(), name) == surfaces.end()) surfaces.push_back(name);
    } catch (const std::exception&) {
      // a damaged frame: removed below all the same
    }
    std::remove(path.c_str());
  }
  std::remove((fs::path(directory) / (basename + ".xdmf")).string().c_str());
  for (const std::string& name : surfaces) std::remove((fs::path(directory) / (name + ".xdmf")).string().c_str());
}

void SnapshotSeries::add_entry(std::size_t index, const std::string& file, double time, long step, std::size_t n,
                               bool vertex_cells, const std::vector<SurfaceSize>& sizes) {
  Entry e{index, file, time, step, n, vertex_cells, {}};
  for (const SurfaceSize& z : sizes) {
    auto it = std::find(surface_names_.begin(), surface_names_.end(), z.name);
    if (it == surface_names_.end()) {
      surface_names_.push_back(z.name);
      it = surface_names_.end() - 1;
    }
    const std::size_t k = static_cast<std::size_t>(it - surface_names_.begin());
    if (e.surfaces.size() <= k) e.surfaces.resize(k + 1, {0, 0, 0});
    e.surfaces[k] = {z.points, z.triangles, 1};
  }
  entries_.push_back(std::move(e));
}

std::string SnapshotSeries::append(const SnapshotFrame& frame) {
  const std::string name = frame_file(basename_, next_index_);
  const std::string path = (fs::path(directory_) / name).string();
  write_snapshot(path, frame);
  std::vector<SurfaceSize> sizes;
  for (const SnapshotSurface& m : frame.surfaces) sizes.push_back({m.name, m.points.size() / 3, m.triangles.size() / 3});
  add_entry(next_index_, name, frame.time, frame.step, frame.n, true, sizes);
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
  for (const Entry& e : entries_) frames.push_back({e.file, e.time, e.n, e.vertex_cells});
  write_file_atomically(xdmf_path(), xdmf_text(basename_, frames));
  // One series per turning surface, over the frames that hold it.
  for (std::size_t k = 0; k < surface_names_.size(); ++k) {
    std::vector<XdmfSurfaceFrame> surface_frames;
    for (const Entry& e : entries_)
      if (k < e.surfaces.size() && e.surfaces[k][2])
        surface_frames.push_back({e.file, e.time, e.surfaces[k][0], e.surfaces[k][1]});
    write_file_atomically((fs::path(directory_) / (surface_names_[k] + ".xdmf")).string(),
                          xdmf_surface_text(surface_names_[k], surface_frames));
  }
}

}  // namespace tumble::io
