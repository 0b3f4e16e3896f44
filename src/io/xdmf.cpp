#include "io/xdmf.hpp"

#include <cstdio>
#include <sstream>

namespace tumble::io {
namespace {

// %.17g round-trips a double, so the time ParaView shows is the time stored.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// File names are ours (<basename>_NNNNNN.h5) but the basename is the user's.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Field {
  const char* name;
  const char* attribute_type;  // XDMF AttributeType
  int components;
  const char* number_type;     // XDMF NumberType
  int precision;               // bytes
};

// Must match the datasets of snapshots.cpp (position is the Geometry).
constexpr Field fields[] = {
    {"velocity", "Vector", 3, "Float", 8},
    {"angular_velocity", "Vector", 3, "Float", 8},
    {"position_body", "Vector", 3, "Float", 8},
    {"radius", "Scalar", 1, "Float", 8},
    {"species", "Scalar", 1, "Int", 4},
    {"id", "Scalar", 1, "Int", 8},
};

void data_item(std::ostringstream& x, const std::string& file, const char* dataset, std::size_t n,
               int components, const char* number_type, int precision) {
  x << "          <DataItem Format=\"HDF\" NumberType=\"" << number_type << "\" Precision=\"" << precision
    << "\" Dimensions=\"" << n;
  if (components > 1) x << ' ' << components;
  x << "\">" << file << ":/" << dataset << "</DataItem>\n";
}

}  // namespace

std::string xdmf_text(const std::string& series_name, const std::vector<XdmfFrame>& frames) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"" << xml_escaped(series_name) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfFrame& f : frames) {
    const std::string file = xml_escaped(f.h5_file);
    x << "      <Grid Name=\"" << file << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << exact(f.time) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.n << "\" NodesPerElement=\"1\"";
    if (f.vertex_cells) {
      // Every point its own vertex cell, listed: ParaView's Xdmf3 readers
      // need the connectivity; the legacy XDMF reader would make it up.
      x << ">\n";
      data_item(x, file, "vertex_cells", f.n, 1, "Int", 4);
      x << "        </Topology>\n";
    } else {
      x << "/>\n";  // a frame from before vertex_cells: legacy reader only
    }
    x << "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(x, file, "position", f.n, 3, "Float", 8);
    x << "        </Geometry>\n";
    for (const Field& a : fields) {
      x << "        <Attribute Name=\"" << a.name << "\" AttributeType=\"" << a.attribute_type
        << "\" Center=\"Node\">\n";
      data_item(x, file, a.name, f.n, a.components, a.number_type, a.precision);
      x << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

std::string xdmf_surface_text(const std::string& name, const std::vector<XdmfSurfaceFrame>& frames) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"" << xml_escaped(name) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string points = "surface_" + name + "_points", triangles = "surface_" + name + "_triangles";
  for (const XdmfSurfaceFrame& f : frames) {
    const std::string file = xml_escaped(f.h5_file);
    x << "      <Grid Name=\"" << file << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << exact(f.time) << "\"/>\n"
      << "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << f.triangles << "\">\n";
    data_item(x, file, triangles.c_str(), f.triangles, 3, "Int", 4);
    x << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(x, file, points.c_str(), f.points, 3, "Float", 8);
    x << "        </Geometry>\n"
      << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace tumble::io
