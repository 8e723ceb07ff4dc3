// Silhouette coverage by scan conversion with integer edge functions (Pineda, "A parallel
// algorithm for polygon rasterization", SIGGRAPH 1988), on a sample grid `factor` times finer
// than the pixels, then counted per pixel.
#include "matgrasp/perception/silhouette_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace matgrasp {

namespace {

constexpr std::int64_t kSub = 256;     // vertex positions in 1/256 of a sample
constexpr double kMaxSample = 2097152;  // 2^21 samples: edge functions stay below 2^61

struct Fixed {
  std::int64_t x, y;
};

}  // namespace

ByteImage silhouette_coverage(const Points& vertices, const LongFaces& faces, const Eigen::Matrix4d& pose_cam,
                              const Eigen::Matrix3d& K, int height, int width, int x0, int y0, int factor) {
  if (factor < 1 || factor > 15)
    throw std::invalid_argument("silhouette_coverage: factor must be 1..15, got " + std::to_string(factor));
  if (height < 1 || width < 1)
    throw std::invalid_argument("silhouette_coverage: the window needs at least one pixel, got " +
                                std::to_string(height) + " x " + std::to_string(width));
  const Eigen::Index nv = vertices.rows();
  if (faces.size() && (faces.minCoeff() < 0 || faces.maxCoeff() >= nv))
    throw std::invalid_argument("silhouette_coverage: a face names a vertex out of range");

  const Eigen::Matrix3d r = pose_cam.topLeftCorner<3, 3>();
  const Vec3 t = pose_cam.topRightCorner<3, 1>();
  Points pc(nv, 3);
  std::vector<double> su(nv), sv(nv);  // sample-grid coordinates: sample s has its centre at s
  for (Eigen::Index i = 0; i < nv; ++i) {
    const Vec3 p = r * vertices.row(i).transpose() + t;
    if (!(p.z() > 1e-6))
      throw std::invalid_argument("pose_cam: the object reaches behind the camera");
    pc.row(i) = p.transpose();
    // pixel u covers samples factor * u ... factor * u + factor - 1, centred on u
    su[i] = (K(0, 0) * p.x() / p.z() + K(0, 2) - x0 + 0.5) * factor - 0.5;
    sv[i] = (K(1, 1) * p.y() / p.z() + K(1, 2) - y0 + 0.5) * factor - 0.5;
    if (!(std::abs(su[i]) < kMaxSample && std::abs(sv[i]) < kMaxSample))
      throw std::invalid_argument("pose_cam: the object projects too far outside the window");
  }

  const int fw = width * factor, fh = height * factor;
  std::vector<std::uint8_t> fine(static_cast<size_t>(fw) * fh, 0);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Index a = faces(f, 0), b = faces(f, 1), c = faces(f, 2);
    // front-facing: the normal points toward the eye at the origin (refine.py's test)
    const Vec3 pa = pc.row(a).transpose(), pb = pc.row(b).transpose(), pcc = pc.row(c).transpose();
    if ((pb - pa).cross(pcc - pa).dot(pa) >= 0) continue;
    Fixed v[3];
    const Eigen::Index ids[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) v[k] = {std::llround(su[ids[k]] * kSub), std::llround(sv[ids[k]] * kSub)};
    // the samples of the fixed-point triangle's bounding box (exact: the values are < 2^53)
    const auto lo = [&](std::int64_t Fixed::*m) {
      return std::ceil(static_cast<double>(std::min({v[0].*m, v[1].*m, v[2].*m})) / kSub);
    };
    const auto hi = [&](std::int64_t Fixed::*m) {
      return std::floor(static_cast<double>(std::max({v[0].*m, v[1].*m, v[2].*m})) / kSub);
    };
    const int sx0 = static_cast<int>(std::max(0.0, lo(&Fixed::x)));
    const int sx1 = static_cast<int>(std::min(fw - 1.0, hi(&Fixed::x)));
    const int sy0 = static_cast<int>(std::max(0.0, lo(&Fixed::y)));
    const int sy1 = static_cast<int>(std::min(fh - 1.0, hi(&Fixed::y)));
    if (sx0 > sx1 || sy0 > sy1) continue;
    // orient counter-clockwise in (x, y) so that the inside has every edge function >= 0
    const std::int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) continue;
    if (area < 0) std::swap(v[1], v[2]);
    // edge k from v[k] to v[k+1]: E(X, Y) = (x1 - x0)(Y - y0) - (y1 - y0)(X - x0) >= 0 inside
    std::int64_t step_x[3], step_y[3], row_e[3];
    const std::int64_t X0 = static_cast<std::int64_t>(sx0) * kSub, Y0 = static_cast<std::int64_t>(sy0) * kSub;
    for (int k = 0; k < 3; ++k) {
      const Fixed& p = v[k];
      const Fixed& q = v[(k + 1) % 3];
      step_x[k] = -(q.y - p.y) * kSub;
      step_y[k] = (q.x - p.x) * kSub;
      row_e[k] = (q.x - p.x) * (Y0 - p.y) - (q.y - p.y) * (X0 - p.x);
    }
    for (int sy = sy0; sy <= sy1; ++sy) {
      std::int64_t e0 = row_e[0], e1 = row_e[1], e2 = row_e[2];
      std::uint8_t* line = fine.data() + static_cast<size_t>(sy) * fw;
      for (int sx = sx0; sx <= sx1; ++sx) {
        if ((e0 | e1 | e2) >= 0) line[sx] = 1;
        e0 += step_x[0], e1 += step_x[1], e2 += step_x[2];
      }
      row_e[0] += step_y[0], row_e[1] += step_y[1], row_e[2] += step_y[2];
    }
  }

  ByteImage out = ByteImage::Zero(height, width);
  const int need = (factor * factor + 1) / 2;  // at least half of the samples
  std::vector<std::uint8_t> column(fw);         // a pixel row's samples summed down each column
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* line = fine.data() + static_cast<size_t>(y) * factor * fw;
    std::copy(line, line + fw, column.begin());
    for (int dy = 1; dy < factor; ++dy) {
      line += fw;
      for (int sx = 0; sx < fw; ++sx) column[sx] += line[sx];
    }
    for (int x = 0, sx = 0; x < width; ++x) {
      int n = 0;
      for (int dx = 0; dx < factor; ++dx) n += column[sx++];
      out(y, x) = n >= need ? 1 : 0;
    }
  }
  return out;
}

}  // namespace matgrasp
