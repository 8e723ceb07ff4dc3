// Which pixels of an image window a triangle mesh covers, seen through a pinhole camera: the
// silhouette that perception's overlap score (python/matgrasp/perception/refine.py,
// silhouette_iou) compares with a segmented region. In C++ because the Python version drew
// each of the coarse mesh's 1-3k front faces with its own cv2.fillConvexPoly call at 4x
// resolution: ~2.8 ms per window, ~11 ms of perception's ~24 ms per object.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "matgrasp/core/types.hpp"

namespace matgrasp {

using ByteImage = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// (height, width) image, 1 where at least half of a pixel's factor x factor evenly spread
// samples fall in a front-facing triangle of the mesh, else 0; factor 1 samples pixel centres
// (what an OpenGL renderer such as MuJoCo's sets). pose_cam places the object in the camera's
// optical frame (z forward, x right, y down), K is the pinhole matrix, (x0, y0) the full-image
// pixel at the window's top-left corner; pixel centres lie at integer coordinates. Samples are
// tested with exact integer edge functions (vertices at 1/256 of a sample), a sample on an edge
// counting as inside, so two triangles sharing an edge leave no crack between them. Throws
// std::invalid_argument where the object reaches behind the camera (z <= 1e-6 m), projects
// beyond 4M samples from the window, for a face naming a missing vertex, a factor outside
// 1..15 or a window without pixels.
ByteImage silhouette_coverage(const Points& vertices, const LongFaces& faces, const Eigen::Matrix4d& pose_cam,
                              const Eigen::Matrix3d& K, int height, int width, int x0, int y0, int factor);

}  // namespace matgrasp
