// io/xdmf: the XML side of a snapshot series. XDMF ("eXtensible Data Model
// and Format") is a small XML file that tells ParaView or VisIt what the HDF5
// datasets mean: here one point cloud (Polyvertex grid) per frame, gathered
// in a temporal collection so that ParaView shows a time slider. The XML
// names each frame's .h5 file relative to the .xdmf, so a run directory can
// be moved or copied as a whole.
#pragma once
#include <string>
#include <vector>

namespace tumble::io {

// What the XDMF file must know about one frame.
struct XdmfFrame {
  std::string h5_file;  // file name relative to the .xdmf file
  double time = 0;      // simulated time [s]
  std::size_t n = 0;    // number of particles
  bool vertex_cells = true;  // the file holds vertex_cells (0..n-1), the explicit connectivity
};

// XDMF 2 text of a temporal collection of Polyvertex grids; the datasets it
// names are those that write_snapshot puts in every frame.
std::string xdmf_text(const std::string& series_name, const std::vector<XdmfFrame>& frames);

// One frame of a turning surface: the frame file, its time and the sizes of
// its surface_<name>_points and surface_<name>_triangles datasets.
struct XdmfSurfaceFrame {
  std::string h5_file;
  double time = 0;
  std::size_t points = 0, triangles = 0;
};

// XDMF 2 text of a temporal collection of Triangle grids, the surface
// `name` of write_snapshot at each frame, so that ParaView shows the vessel
// turning with the particles of the same frames.
std::string xdmf_surface_text(const std::string& name, const std::vector<XdmfSurfaceFrame>& frames);

}  // namespace tumble::io
