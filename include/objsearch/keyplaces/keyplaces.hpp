#pragma once
// Key-places (Omega^2 Sec. IV-A). Container key-places: base positions on
// the free floor from which the whole container is within reach and its
// inside is seen (one per container by default, Omega^2's decomposition;
// more, up to max_per_container, when no single position sees it all).
// Viewpoint key-places: Gonzalez-Banos's randomised art-gallery sampling on
// the open-space voxels (dual sampling: candidates are drawn from where an
// uncovered voxel can be seen from), then a greedy set cover that drops
// redundant ones, counting what container key-places already see.
#include <cstdint>
#include <functional>
#include <vector>

#include "objsearch/perception/cells.hpp"
#include "objsearch/perception/occlusion.hpp"

namespace objsearch::keyplaces {

struct KeyplaceOptions {
  /// Base-to-point horizontal reach. Without `reach_score`, every corner
  /// of a container's regions must be within it; with it, some point of the
  /// container's footprint must be, and `reach_score` decides.
  double reach = 1.5;
  /// Real reachability (the builder passes IK on the container's grasps):
  /// the share in [0, 1] of container `ci`'s objects the robot can grasp
  /// standing at (x, y) facing the container. Candidates that see at least
  /// half as much of the inside as the best are tried nearest the container
  /// first, lazily: the first that reaches every object wins, else the best
  /// of the first `reach_tests`. Called from several threads at once.
  /// `cutoff` is the best score so far: once the share provably cannot
  /// exceed it, the score may stop and return any value <= cutoff (such a
  /// candidate is never chosen, so the choice is the same).
  std::function<double(int ci, double x, double y, double cutoff)> reach_score;
  int reach_tests = 24;
  /// When none of those reaches every object: rounds of a climb from the
  /// best, testing the 16 positions two and four grid steps around it and
  /// moving to a better one (0: no climb).
  int reach_climb = 2;
  /// Candidate base positions are on this grid over the floor.
  double grid_step = 0.05;
  /// Container cells sampled to score a candidate's view of the inside.
  int score_samples = 600;
  /// Stop adding container key-places once this fraction is seen.
  double container_coverage = 0.999;
  /// ... and never add one that sees less than this share of them anew
  /// (what no key-place sees is reported as unseen weight).
  double container_min_gain = 0.02;
  /// At most this many key-places per container (0: no limit). One is
  /// Omega^2's decomposition (and Dogar's setting for a single container):
  /// with more, a hidden cell is seen from two key-places, which breaks
  /// Omega^2's assumptions, and its planners fall back to the flat search
  /// (docs/omega2.md); more see more of deep shelves.
  int max_per_container = 1;
  // Art-gallery sampling.
  int candidates_per_voxel = 12;  ///< dual samples per uncovered voxel
  int max_rounds = 400;
  double open_coverage = 0.98;    ///< stop when this share of open voxels is covered
  /// The set cover never keeps a viewpoint that sees less than this share of
  /// the open voxels anew. A viewpoint is a trip; the last few of a full
  /// cover each show a sliver (on Pomaria2 the 13th to 27th add < 0.3% of
  /// the open space each) and make the key-place tour, which every planner
  /// must order, grow from about 10 to 27 stops. 1% gives counts near
  /// Omega^2's (docs/perception.md); what is left unseen is reported. The
  /// builder takes it from the scene (open_space.viewpoint_min_gain).
  double open_min_gain = 0.01;
  /// How the robot looks at a key-place (perception/scan.hpp): coverage is
  /// scored over every placement of its scan.
  perception::CameraRig rig;
};

/// Where the robot's base may stand: a disc of the robot's radius inside a
/// floor area and clear of the bounding boxes of every static part and
/// object that starts below the robot's height.
class FreeFloor {
 public:
  explicit FreeFloor(const geometry::Scene& scene);
  bool free(double x, double y) const;
  const geometry::Aabb& bounds() const { return bounds_; }

 private:
  const geometry::Scene* scene_;
  std::vector<geometry::Aabb> obstacles_;
  geometry::Aabb bounds_;
};

struct KeyplaceSet {
  std::vector<perception::KeyplaceCamera> keyplaces;  ///< containers first, then viewpoints
  /// Open-space voxels no key-place sees (share of open cells).
  double open_uncovered = 0.0;
  std::size_t viewpoint_samples = 0;  ///< before set cover
};

/// Container key-places (one or more per container, in container order;
/// ids "<container>" or "<container>#2"...). Throws when a container has no
/// free base position within reach. Progress: "container key-places".
std::vector<perception::KeyplaceCamera> container_keyplaces(const geometry::Scene& scene,
                                                            const perception::CellSet& cells,
                                                            const perception::RayScene& rays,
                                                            const KeyplaceOptions& options,
                                                            const RunContext& ctx = {});

/// Container key-places plus viewpoints covering the open-space cells (their
/// sampling seeded by ctx.seed). Progress: "container key-places", then
/// "viewpoint sampling" (covered share, in thousandths).
KeyplaceSet compute_keyplaces(const geometry::Scene& scene, const perception::CellSet& cells,
                              const perception::RayScene& rays, const KeyplaceOptions& options = {},
                              const RunContext& ctx = {});

}  // namespace objsearch::keyplaces
