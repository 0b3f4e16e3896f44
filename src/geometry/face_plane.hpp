// geometry/face_plane: a plane as a point on it and its unit normal into the
// free side (the tote's exact faces, the drum's fixed end plates, the
// planes that bound a grid's free volume). Body frame, metres.
#pragma once
#include <Eigen/Core>

namespace tumble::geometry {

struct FacePlane {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
};

}  // namespace tumble::geometry
