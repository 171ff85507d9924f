// Voxels merged into boxes: the swept-volume check meets each occluded cell
// of a key-place as an obstacle, tens of thousands of 1 cm voxels per
// container; merged, the same union is a few hundred boxes.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "stages.hpp"

namespace objsearch::builder::detail {

std::vector<VoxelBox> merge_voxels(const std::vector<geometry::Pose>& voxels, double size) {
  std::vector<VoxelBox> out;
  if (voxels.empty()) return out;
  // One grid per rotation and lattice offset (two containers of the same
  // yaw need not share a lattice); its origin is its first voxel's centre.
  std::map<std::array<long long, 7>, std::vector<std::size_t>> by_rotation;
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    const Eigen::Quaterniond q(voxels[v].linear());
    const Eigen::Vector4d c = q.w() < 0 ? -q.coeffs() : q.coeffs();
    std::array<long long, 7> key{};
    for (int i = 0; i < 4; ++i) key[i] = std::llround(c[i] * 1e9);
    const Vec3 lattice = voxels[v].linear().transpose() * voxels[v].translation() / size;
    for (int i = 0; i < 3; ++i) key[4 + i] = std::llround((lattice[i] - std::round(lattice[i])) * 1e4);
    by_rotation[key].push_back(v);
  }
  for (const auto& [key, members] : by_rotation) {
    const geometry::Pose& first = voxels[members.front()];
    const Eigen::Matrix3d rot = first.linear();
    const Vec3 origin = first.translation();
    using Cell = std::array<long long, 3>;  // (z, y, x): sorted so that x runs are adjacent
    std::vector<Cell> grid;
    bool on_grid = true;
    for (std::size_t v : members) {
      const Vec3 local = rot.transpose() * (voxels[v].translation() - origin) / size;
      Cell c{std::llround(local.z()), std::llround(local.y()), std::llround(local.x())};
      on_grid = on_grid && (local - Vec3(c[2], c[1], c[0])).cwiseAbs().maxCoeff() < 1e-6;
      grid.push_back(c);
    }
    auto emit = [&](long long x0, long long x1, long long y0, long long y1, long long z0, long long z1) {
      VoxelBox b;
      b.size = Vec3(x1 - x0 + 1, y1 - y0 + 1, z1 - z0 + 1) * size;
      b.pose = first;
      b.pose.translation() = origin + rot * (0.5 * Vec3(x0 + x1, y0 + y1, z0 + z1) * size);
      out.push_back(b);
    };
    if (!on_grid) {  // not one grid after all (rounding at a lattice key's edge): each voxel alone
      for (std::size_t v : members) out.push_back({voxels[v], Vec3::Constant(size)});
      continue;
    }
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    // Runs along x, then runs of equal x-runs along y, then along z.
    using Run = std::tuple<long long, long long, long long, long long>;  // (z, x0, x1, y)
    std::vector<Run> runs;
    for (std::size_t a = 0; a < grid.size();) {
      std::size_t b = a + 1;
      while (b < grid.size() && grid[b][0] == grid[a][0] && grid[b][1] == grid[a][1] && grid[b][2] == grid[b - 1][2] + 1) ++b;
      runs.emplace_back(grid[a][0], grid[a][2], grid[b - 1][2], grid[a][1]);
      a = b;
    }
    std::sort(runs.begin(), runs.end());
    using Slab = std::tuple<long long, long long, long long, long long, long long>;  // (x0, x1, y0, y1, z)
    std::vector<Slab> slabs;
    for (std::size_t a = 0; a < runs.size();) {
      std::size_t b = a + 1;
      const auto [z, x0, x1, y] = runs[a];
      while (b < runs.size() && std::get<0>(runs[b]) == z && std::get<1>(runs[b]) == x0 && std::get<2>(runs[b]) == x1 &&
             std::get<3>(runs[b]) == std::get<3>(runs[b - 1]) + 1)
        ++b;
      slabs.emplace_back(x0, x1, y, std::get<3>(runs[b - 1]), z);
      a = b;
    }
    std::sort(slabs.begin(), slabs.end());
    for (std::size_t a = 0; a < slabs.size();) {
      std::size_t b = a + 1;
      const auto [x0, x1, y0, y1, z] = slabs[a];
      while (b < slabs.size() && std::get<0>(slabs[b]) == x0 && std::get<1>(slabs[b]) == x1 &&
             std::get<2>(slabs[b]) == y0 && std::get<3>(slabs[b]) == y1 && std::get<4>(slabs[b]) == std::get<4>(slabs[b - 1]) + 1)
        ++b;
      emit(x0, x1, y0, y1, z, std::get<4>(slabs[b - 1]));
      a = b;
    }
  }
  return out;
}

}  // namespace objsearch::builder::detail
