// Silhouette coverage: exact pixel counts of squares whose edges lie on pixel edges or through
// pixel centres, a sphere's projected disc, windows that are crops of one image, the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "matgrasp/perception/silhouette_coverage.hpp"

using namespace matgrasp;

namespace {

const Eigen::Matrix4d kIdentity = Eigen::Matrix4d::Identity();

// Pinhole with fx = fy = 100 px: at z = 1 m, x = (u - cx) / 100.
Eigen::Matrix3d camera(double cx = 0, double cy = 0) {
  Eigen::Matrix3d k;
  k << 100, 0, cx, 0, 100, cy, 0, 0, 1;
  return k;
}

// A square facing the camera at z = 1 between image coordinates (u0, v0) and (u1, v1),
// split along its diagonal; wound so that its normal points to the camera (front-facing),
// or away with `back`.
void square(double u0, double v0, double u1, double v1, bool back, Points& v, LongFaces& f) {
  v.resize(4, 3);
  v << u0 / 100, v0 / 100, 1, u1 / 100, v0 / 100, 1, u1 / 100, v1 / 100, 1, u0 / 100, v1 / 100, 1;
  f.resize(2, 3);
  // (v1 - v0) x (v2 - v0) = +z for this order: pointing away from the eye, so reverse it
  if (back)
    f << 0, 1, 2, 0, 2, 3;
  else
    f << 0, 2, 1, 0, 3, 2;
}

long covered(const ByteImage& im) { return static_cast<long>(im.cast<long>().sum()); }

}  // namespace

TEST(SilhouetteCoverage, SquareOnPixelEdgesCoversExactlyItsPixels) {
  Points v;
  LongFaces f;
  square(9.5, 4.5, 19.5, 24.5, false, v, f);  // pixels 10..19 x 5..24
  for (int factor : {1, 2, 4, 5}) {
    const ByteImage im = silhouette_coverage(v, f, kIdentity, camera(), 40, 40, 0, 0, factor);
    EXPECT_EQ(covered(im), 10 * 20) << factor;
    EXPECT_EQ(im.block(5, 10, 20, 10).minCoeff(), 1) << factor;
  }
}

TEST(SilhouetteCoverage, BackFacesAreNotDrawn) {
  Points v;
  LongFaces f;
  square(9.5, 4.5, 19.5, 24.5, true, v, f);
  EXPECT_EQ(covered(silhouette_coverage(v, f, kIdentity, camera(), 40, 40, 0, 0, 4)), 0);
}

TEST(SilhouetteCoverage, NoCrackAlongTheSharedDiagonal) {
  // corners on pixel centres: the diagonal passes through the centres (k, k); a sample on an
  // edge counts as inside, so the 11 x 11 centres are all set, the diagonal's included
  Points v;
  LongFaces f;
  square(10, 10, 20, 20, false, v, f);
  const ByteImage im = silhouette_coverage(v, f, kIdentity, camera(), 32, 32, 0, 0, 1);
  EXPECT_EQ(covered(im), 11 * 11);
  for (int k = 10; k <= 20; ++k) EXPECT_EQ(im(k, k), 1) << k;
}

TEST(SilhouetteCoverage, SphereCoversItsProjectedDisc) {
  // a UV sphere of radius 5 cm, 50 cm in front of a 500 px camera: its outline is the circle of
  // radius f tan(asin(R / d)) = 50.25 px. 1 % of the disc's 7.9k pixels: the 96-gon outline
  // misses 0.07 % of the area, the half-covered rule a few pixels of the 316 px rim.
  const int nu = 96, nv = 48;
  const double R = 0.05;
  Points v(2 + (nv - 1) * nu, 3);
  v.row(0) << 0, 0, R;
  v.row(1) << 0, 0, -R;
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
      v.row(2 + (j - 1) * nu + i) << R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), R * std::cos(th);
    }
  auto ring = [&](int j, int i) { return static_cast<std::int64_t>(2 + (j - 1) * nu + (i % nu)); };
  LongFaces f(2 * nu * (nv - 1), 3);
  Eigen::Index k = 0;
  for (int i = 0; i < nu; ++i) {
    f.row(k++) << 0, ring(1, i), ring(1, i + 1);
    f.row(k++) << 1, ring(nv - 1, i + 1), ring(nv - 1, i);
    for (int j = 1; j < nv - 1; ++j) {
      f.row(k++) << ring(j, i), ring(j + 1, i), ring(j + 1, i + 1);
      f.row(k++) << ring(j, i), ring(j + 1, i + 1), ring(j, i + 1);
    }
  }
  Eigen::Matrix4d pose = kIdentity;
  pose(2, 3) = 0.5;
  Eigen::Matrix3d K;
  K << 500, 0, 80, 0, 500, 70, 0, 0, 1;
  const double r = 500 * std::tan(std::asin(R / 0.5));
  for (int factor : {1, 4}) {
    const ByteImage im = silhouette_coverage(v, f, pose, K, 160, 150, 0, 0, factor);
    EXPECT_NEAR(static_cast<double>(covered(im)), M_PI * r * r, 0.01 * M_PI * r * r) << factor;
    EXPECT_EQ(im(70, 80), 1);
    EXPECT_EQ(im(70, 80 + 52), 0);  // just outside the outline
    EXPECT_EQ(im(70, 80 + 48), 1);  // just inside
  }
}

TEST(SilhouetteCoverage, AWindowIsACropOfTheImage) {
  Points v;
  LongFaces f;
  square(13.2, 7.7, 61.9, 33.4, false, v, f);
  const ByteImage full = silhouette_coverage(v, f, kIdentity, camera(), 50, 80, 0, 0, 4);
  const ByteImage window = silhouette_coverage(v, f, kIdentity, camera(), 30, 40, 30, 12, 4);
  EXPECT_TRUE(window == full.block(12, 30, 30, 40));
  EXPECT_GT(covered(window), 0);
}

TEST(SilhouetteCoverage, RefusesWhatItCannotDraw) {
  Points v;
  LongFaces f;
  square(9.5, 4.5, 19.5, 24.5, false, v, f);
  Eigen::Matrix4d behind = kIdentity;
  behind(2, 3) = -2;
  EXPECT_THROW(silhouette_coverage(v, f, behind, camera(), 40, 40, 0, 0, 4), std::invalid_argument);
  EXPECT_THROW(silhouette_coverage(v, f, kIdentity, camera(), 40, 40, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(silhouette_coverage(v, f, kIdentity, camera(), 40, 40, 0, 0, 16), std::invalid_argument);
  EXPECT_THROW(silhouette_coverage(v, f, kIdentity, camera(), 0, 40, 0, 0, 4), std::invalid_argument);
  LongFaces bad = f;
  bad(1, 2) = 4;
  EXPECT_THROW(silhouette_coverage(v, bad, kIdentity, camera(), 40, 40, 0, 0, 4), std::invalid_argument);
  Points far = v;
  far(0, 2) = 1e-5;  // 1e7 px off the window
  EXPECT_THROW(silhouette_coverage(far, f, kIdentity, camera(), 40, 40, 0, 0, 4), std::invalid_argument);
}
