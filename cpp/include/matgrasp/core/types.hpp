// Shared array types and the exception the core raises on bad input.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace matgrasp {

// Row-major so numpy sees C-contiguous (N, 3) arrays without a copy.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Faces = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;
using LongFaces = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor>;  // numpy's default integers
using Vector = Eigen::VectorXd;
using IndexVector = Eigen::Matrix<std::int32_t, Eigen::Dynamic, 1>;
using Vec3 = Eigen::Vector3d;

// Bad input: raised as matgrasp.MeshError / ValueError in Python.
class MeshError : public std::invalid_argument {
 public:
  explicit MeshError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace matgrasp
