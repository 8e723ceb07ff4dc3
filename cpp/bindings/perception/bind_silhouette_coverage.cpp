#include "../bindings.hpp"
#include "matgrasp/perception/silhouette_coverage.hpp"

using namespace matgrasp;

void expose_silhouette_coverage(py::module_& m) {
  m.def(
      "_silhouette_coverage",
      [](const Points& vertices, const LongFaces& faces, const Eigen::Matrix4d& pose_cam, const Eigen::Matrix3d& K,
         int height, int width, int x0, int y0, int factor) {
        py::gil_scoped_release release;
        return silhouette_coverage(vertices, faces, pose_cam, K, height, width, x0, y0, factor);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("pose_cam"), py::arg("K"), py::arg("height"), py::arg("width"),
      py::arg("x0"), py::arg("y0"), py::arg("factor"),
      "(height, width) uint8, 1 where at least half of a pixel's factor x factor samples fall in a front-facing "
      "triangle of the mesh at pose_cam (object in the camera's optical frame) seen through K, for the window whose "
      "top-left pixel is (x0, y0)");
}
