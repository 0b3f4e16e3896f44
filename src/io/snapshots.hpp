// io/snapshots: particle snapshots for ParaView and `tumble analyze`.
// A series is a directory holding
//   <basename>_000000.h5, <basename>_000001.h5, ...   one HDF5 file per frame
//   <basename>.xdmf                                   the index ParaView opens
// Every file is written to a temporary name and renamed, and the .xdmf is
// rewritten after each frame, so at any moment it lists exactly the frames
// that are complete on disk.
//
// Frame file layout (root group):
//   position, position_body, velocity, angular_velocity   float64 [n, 3]
//   radius float64 [n]; species int32 [n]; id int64 [n]
//   attributes: time, revolutions (float64), step, n (int64),
//               format = "tumble snapshot 1" (string)
// and, in blender runs, the body's pose and the turning surfaces:
//   rotation_matrix float64 [3, 3] (body -> lab, row-major), rotation_axis,
//   rotation_centre float64 [3]; attribute rotation_angle (rad, since the
//   start of the rotation); for each surface S (vessel, baffle):
//   surface_S_points float64 [m, 3] (lab frame), surface_S_triangles int32
//   [k, 3]; each surface gets its own S.xdmf series next to <basename>.xdmf.
#pragma once
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace tumble::io {

// A triangle mesh that turns with the body, in the lab frame of the frame.
struct SnapshotSurface {
  std::string name;             // letters, digits and '_' only: part of dataset and file names
  std::vector<double> points;   // m*3, lab frame [m]
  std::vector<int> triangles;   // k*3, indices into points
};

struct SnapshotFrame {
  double time = 0;         // simulated time [s]
  double revolutions = 0;  // vessel revolutions since the start
  long step = 0;
  std::size_t n = 0;
  std::vector<double> position;          // n*3, lab frame [m]
  std::vector<double> position_body;     // n*3, vessel (body) frame [m]
  std::vector<double> velocity;          // n*3 [m/s]
  std::vector<double> angular_velocity;  // n*3 [rad/s]
  std::vector<double> radius;            // n [m]
  std::vector<int> species;              // n
  std::vector<long long> id;             // n, global particle id
  // Blender runs: the body's pose at this frame, and its surfaces.
  bool has_pose = false;
  double rotation_angle = 0;                // rad
  std::vector<double> rotation_matrix;      // 9, body -> lab, row-major
  std::vector<double> rotation_axis;        // 3, unit, lab frame
  std::vector<double> rotation_centre;      // 3, a point on the axis [m]
  std::vector<SnapshotSurface> surfaces;
};

// One frame file, written atomically. Throws, naming the field, if an array
// does not hold n (or n*3) values.
void write_snapshot(const std::string& h5_path, const SnapshotFrame& frame);

// Reads a frame written by write_snapshot; errors name the file and dataset.
SnapshotFrame read_snapshot(const std::string& h5_path);

// The frame files of a series, sorted by frame index (full paths).
std::vector<std::string> list_snapshot_frames(const std::string& directory,
                                              const std::string& basename = "particles");

class SnapshotSeries {
 public:
  // Starts a new series in `directory` (created if needed). Refuses, rather
  // than mixing two runs, a directory that already holds frames of this
  // basename: continue them with reopen() or remove them with remove().
  explicit SnapshotSeries(std::string directory, std::string basename = "particles");

  // Continues an existing series after a restart from the checkpoint taken
  // at `restart_step`. Frames with a later step were written after that
  // checkpoint and will be computed again, so they are deleted (after the
  // .xdmf stops listing them). An empty or absent series is started anew.
  static SnapshotSeries reopen(std::string directory, std::string basename = "particles",
                               long restart_step = std::numeric_limits<long>::max());

  // Deletes the frames and .xdmf of a series (for an explicit --overwrite).
  static void remove(const std::string& directory, const std::string& basename = "particles");

  // Writes the next frame file, then rewrites the .xdmf. Returns the path of
  // the frame file.
  std::string append(const SnapshotFrame& frame);

  std::size_t frames() const { return entries_.size(); }
  std::vector<std::string> frame_paths() const;
  std::string xdmf_path() const;
  const std::string& directory() const { return directory_; }
  const std::string& basename() const { return basename_; }

 private:
  struct Entry {
    std::size_t index;
    std::string file;  // relative to directory_
    double time;
    long step;
    std::size_t n;
    bool vertex_cells;  // the frame holds the vertex_cells dataset
    std::vector<std::array<std::size_t, 3>> surfaces;  // per surface index in surface_names_: points, triangles, present
  };
  struct SurfaceSize {
    std::string name;
    std::size_t points, triangles;
  };
  void add_entry(std::size_t index, const std::string& file, double time, long step, std::size_t n,
                 bool vertex_cells, const std::vector<SurfaceSize>& sizes);
  struct Continue {};
  SnapshotSeries(Continue, std::string directory, std::string basename);
  void write_xdmf() const;

  std::string directory_;
  std::string basename_;
  std::vector<Entry> entries_;
  std::vector<std::string> surface_names_;  // every surface seen in a frame, first seen first
  std::size_t next_index_ = 0;
};

}  // namespace tumble::io
