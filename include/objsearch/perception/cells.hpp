#pragma once
// Cells: where the target may be. Voxels fill the container regions (and
// the open space at its own voxel size); poses are target placements
// (x, y, yaw) on the support surfaces. A cell that meets an object or the
// static world, or lies outside every container region, is dropped.
// Each cell carries the points that must be seen for it to count as seen:
// a voxel its centre, a pose the target's surface samples (Dogar Sec. 6:
// the target is seen only when entirely visible).
#include <cstdint>
#include <vector>

#include "objsearch/geometry/scene.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::perception {

using geometry::Vec3;

struct Cell {
  Vec3 centre = Vec3::Zero();
  double yaw = 0.0;    ///< poses only
  int container = -1;  ///< scene container index; -1: open space
  double weight = 0.0;
  std::uint32_t first_sample = 0;
  std::uint32_t num_samples = 0;
};

struct CellSet {
  geometry::CellModel::Kind kind = geometry::CellModel::Kind::Voxels;
  std::vector<Cell> cells;
  /// Sample points and their outward normals (a voxel's centre has normal
  /// zero: seen from anywhere).
  std::vector<Vec3> samples;
  std::vector<Vec3> normals;
  // What was dropped, for the report.
  std::size_t dropped_colliding = 0;
  double dropped_colliding_weight = 0.0;
};

struct CellOptions {
  /// A pose is tested for collision lifted by this much, so that resting on
  /// its support surface does not count as meeting it.
  double support_clearance = 1e-3;
};

/// Uses ctx.threads; throws Stopped when ctx says stop.
CellSet make_cells(const geometry::Scene& scene, const CellOptions& options = {}, const RunContext& ctx = {});

/// The target's surface samples in its own frame (bottom face excluded: it
/// rests on the surface), with outward normals.
void target_samples(const geometry::Shape& target, int per_edge, std::vector<Vec3>& points,
                    std::vector<Vec3>& normals);

}  // namespace objsearch::perception
