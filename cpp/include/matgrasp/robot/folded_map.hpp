// The lookup of the folded reachability map (python/matgrasp/robot/reachability_folded.py
// builds and owns the map; its docstring has the geometry). In C++ because the numpy version
// cost 19 us per pose batched and 0.8 ms for one pose, nearly all of it numpy's per-call
// overhead over the 64-cell neighbourhood.
#pragma once

#include <cstddef>
#include <cstdint>

namespace matgrasp {

struct FoldedMapGrid {
  double axis_x = 0, axis_y = 0;          // the yaw axis in the robot frame
  double yaw_lower = 0, yaw_upper = 0;    // its limits as world yaw (rad)
  double origin_rho = 0, origin_z = 0;    // the (rho, z) grid's lower corner (m)
  double position_resolution = 0;         // m per cell
  double orientation_resolution = 0;      // rad per cell
  std::int64_t shape[5] = {0, 0, 0, 0, 0};  // cells per axis: rho, z, roll, pitch, yaw
};

// For each of n poses (row-major 4x4, 16 doubles each): did the arm alone reach its canonical
// cell (with neighbours: any of the 64 cells around its point, and one azimuth sector wider
// on each side) at an azimuth a yaw within the limits turns into the pose's? table: canonical
// cell id -> row of `sectors` (-1: never reached), table_size = the product of shape;
// sectors: per row a 64-bit azimuth mask. The same arithmetic, in the same order, as the
// numpy version it replaced. Throws std::invalid_argument for a pose that is not a finite rigid
// transform, and for a grid or a table that does not fit (a row past `rows`).
void folded_map_reachable(const FoldedMapGrid& grid, const double* poses, std::size_t n, const std::int32_t* table,
                          std::int64_t table_size, const std::uint64_t* sectors, std::int64_t rows, bool neighbours,
                          bool* out);

}  // namespace matgrasp
