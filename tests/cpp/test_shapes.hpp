// Small analytic solids for the C++ tests.
#pragma once

#include <cmath>
#include <string>

#include "matgrasp/geometry/mesh.hpp"

namespace matgrasp::test {

// The source tree's data: test inputs only (the library knows no data path).
inline const std::string kSourceDir = MATGRASP_SOURCE_DIR;
inline const std::string kHandsDir = kSourceDir + "/data/hands";

using LongFaces = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

inline void box_arrays(double a, double b, double c, Points& v, LongFaces& f) {
  v.resize(8, 3);
  int i = 0;
  for (double x : {-a, a})
    for (double y : {-b, b})
      for (double z : {-c, c}) v.row(i++) << x, y, z;
  f.resize(12, 3);
  f << 0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3;
}

inline TriangleMesh box(double a = 1.0, double b = 0.75, double c = 0.5) {
  Points v;
  LongFaces f;
  box_arrays(a, b, c, v, f);
  return make_mesh(v, f);
}

// Torus around z, major radius R, tube radius r, nu x nv quads.
inline TriangleMesh torus(double R = 1.0, double r = 0.3, int nu = 240, int nv = 80) {
  Points v(nu * nv, 3);
  LongFaces f(2 * nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v.row(i * nv + j) << (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b);
      const int p = i * nv + j, q = ((i + 1) % nu) * nv + j, s = ((i + 1) % nu) * nv + (j + 1) % nv,
                t = i * nv + (j + 1) % nv;
      f.row(2 * p) << p, q, s;
      f.row(2 * p + 1) << p, s, t;
    }
  return make_mesh(v, f);  // repair orients it outward
}

}  // namespace matgrasp::test
