// The folded reachability map's lookup (see folded_map.hpp): per pose its canonical cell
// coordinates, the cells to look at, their azimuth masks and the yaw window.
#include "matgrasp/robot/folded_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace matgrasp {

namespace {

constexpr int kSectors = 64;
constexpr double kPi = 3.14159265358979323846;

// numpy's float remainder: fmod, moved to the divisor's sign.
double remainder_of(double a, double b) {
  double m = std::fmod(a, b);
  if (m != 0) {
    if ((b < 0) != (m < 0)) m += b;
  } else {
    m = std::copysign(0.0, b);
  }
  return m;
}

std::int64_t floor_mod(std::int64_t a, std::int64_t b) {
  const std::int64_t m = a % b;
  return (m != 0 && ((m < 0) != (b < 0))) ? m + b : m;
}

std::int64_t sector_of(double phi) {
  const double wrapped = remainder_of(phi + kPi, 2 * kPi) - kPi;
  return floor_mod(static_cast<std::int64_t>(std::floor((wrapped + kPi) / (2 * kPi) * kSectors)), kSectors);
}

// The sectors of the arm-alone azimuths phi - yaw for yaw within the limits, `widen` sectors
// more each side.
std::uint64_t window(const FoldedMapGrid& g, double phi, int widen) {
  const double w = widen * 2 * kPi / kSectors;
  const std::int64_t a = sector_of(phi - g.yaw_upper - w);
  const std::int64_t b = sector_of(phi - g.yaw_lower + w);
  const std::int64_t width = floor_mod(b - a, kSectors) + 1;
  const std::uint64_t ones =
      width >= kSectors ? ~std::uint64_t{0} : (std::uint64_t{1} << std::min<std::int64_t>(width, 63)) - 1;
  if (a == 0) return ones;
  return (ones << a) | (ones >> (kSectors - a));
}

// Cell id of integer cell coordinates, -1 outside the position grid (orientation indices
// past the last cell are the last cell; they are never negative, the angles being shifted to
// >= 0, but are clamped there too so that no id can fall outside the table).
std::int64_t cell_id(const FoldedMapGrid& g, const std::int64_t c[5]) {
  for (int k = 0; k < 2; ++k)
    if (c[k] < 0 || c[k] >= g.shape[k]) return -1;
  std::int64_t id = 0;
  for (int k = 0; k < 5; ++k) id = id * g.shape[k] + (k < 2 ? c[k] : std::clamp<std::int64_t>(c[k], 0, g.shape[k] - 1));
  return id;
}

// check_pose's rule (matgrasp.robot.ik): finite, the rotation orthonormal to 1e-6, the last
// row (0, 0, 0, 1) to 1e-9.
void check_pose(const double* T, std::size_t i) {
  for (int k = 0; k < 16; ++k)
    if (!std::isfinite(T[k])) throw std::invalid_argument("poses: pose " + std::to_string(i) + " is not finite");
  double worst = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double d = T[4 * a] * T[4 * b] + T[4 * a + 1] * T[4 * b + 1] + T[4 * a + 2] * T[4 * b + 2];
      worst = std::max(worst, std::abs(d - (a == b ? 1.0 : 0.0)));
    }
  const double last = std::max({std::abs(T[12]), std::abs(T[13]), std::abs(T[14]), std::abs(T[15] - 1)});
  if (worst > 1e-6 || last > 1e-9)
    throw std::invalid_argument("poses: pose " + std::to_string(i) +
                                ": the rotation part must be orthonormal and the last row (0, 0, 0, 1)");
}

}  // namespace

void folded_map_reachable(const FoldedMapGrid& g, const double* poses, std::size_t n, const std::int32_t* table,
                          std::int64_t table_size, const std::uint64_t* sectors, std::int64_t rows, bool neighbours,
                          bool* out) {
  std::int64_t cells = 1;
  for (std::int64_t s : g.shape) {
    if (s < 1) throw std::invalid_argument("folded map: every axis needs at least one cell");
    cells *= s;
  }
  if (cells != table_size)
    throw std::invalid_argument("folded map: the cell table has " + std::to_string(table_size) + " entries, the grid " +
                                std::to_string(cells) + " cells");
  if (!(g.position_resolution > 0) || !(g.orientation_resolution > 0))
    throw std::invalid_argument("folded map: resolutions must be > 0");
  const double span[5] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                          2 * kPi / g.orientation_resolution, kPi / g.orientation_resolution,
                          2 * kPi / g.orientation_resolution};
  auto mask_of = [&](std::int64_t id) -> std::uint64_t {
    if (id < 0) return 0;
    const std::int32_t row = table[id];
    if (row < 0) return 0;
    if (row >= rows) throw std::invalid_argument("folded map: the cell table names a row past the sector masks");
    return sectors[row];
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double* T = poses + 16 * i;
    check_pose(T, i);
    const double dx = T[3] - g.axis_x, dy = T[7] - g.axis_y;
    const double rho = std::hypot(dx, dy);
    const double phi = std::atan2(dy, dx);
    const double c = std::cos(phi), s = std::sin(phi);
    // Rz(-phi) R: rows 0 and 1 mixed; its Euler XYZ angles (euler_xyz), shifted to >= 0
    const double r00 = c * T[0] + s * T[4], r10 = -s * T[0] + c * T[4];
    const double roll = std::atan2(T[9], T[10]);
    const double pitch = std::asin(std::clamp(-T[8], -1.0, 1.0));
    const double yaw = std::atan2(r10, r00);
    const double x[5] = {(rho - g.origin_rho) / g.position_resolution, (T[11] - g.origin_z) / g.position_resolution,
                         (roll + kPi) / g.orientation_resolution, (pitch + kPi / 2) / g.orientation_resolution,
                         (yaw + kPi) / g.orientation_resolution};
    std::int64_t base[5];
    for (int k = 0; k < 5; ++k) base[k] = static_cast<std::int64_t>(std::floor(x[k]));
    if (!neighbours) {
      out[i] = (mask_of(cell_id(g, base)) & window(g, phi, 0)) != 0;
      continue;
    }
    // Its own cell and per axis the next one on the side its point is nearer to; the last
    // roll and yaw cells are short, so there both neighbours (is_reachable's docstring).
    std::int64_t step[5], other[5];
    for (int k = 0; k < 5; ++k) {
      const double upper = std::min(static_cast<double>(base[k] + 1), span[k]);
      step[k] = (upper - x[k] < x[k] - static_cast<double>(base[k])) ? 1 : -1;
      const bool partial = (k == 2 || k == 4) && base[k] == g.shape[k] - 1 && span[k] < static_cast<double>(g.shape[k]);
      other[k] = partial ? -step[k] : step[k];
    }
    // The second 32 repeat the first unless an axis is partial; the answer is whether any
    // cell's mask meets the window, so the first that does ends the search.
    const bool twice = !std::equal(step, step + 5, other);
    const std::uint64_t win = window(g, phi, 1);
    bool hit = false;
    for (int half = 0; half < (twice ? 2 : 1) && !hit; ++half)
      for (int bits = 0; bits < 32 && !hit; ++bits) {
        std::int64_t cell[5];
        for (int k = 0; k < 5; ++k) cell[k] = base[k] + ((bits >> k) & 1) * (half ? other[k] : step[k]);
        cell[2] = floor_mod(cell[2], g.shape[2]);
        cell[4] = floor_mod(cell[4], g.shape[4]);
        cell[3] = std::clamp<std::int64_t>(cell[3], 0, g.shape[3] - 1);
        hit = (mask_of(cell_id(g, cell)) & win) != 0;
      }
    out[i] = hit;
  }
}

}  // namespace matgrasp
