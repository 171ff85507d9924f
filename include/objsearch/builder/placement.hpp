#pragma once
// Placement (Dogar et al. Sec. 7): where a picked object is put down, and
// what that costs. A placement must create no new visibility or
// accessibility relation, so the plan's order-independent pick times stay
// true. docs/execution.md, "Placement", is the contract.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/geometry/scene.hpp"
#include "objsearch/perception/cells.hpp"

namespace objsearch::builder {

struct PlacementOptions {
  enum class Strategy {
    /// Fixed poses on the scene's placement_surfaces (the paper's default),
    /// one per object, chosen before planning. A scene without surfaces:
    /// no placement is modelled (the pick times stay as they are).
    surfaces,
    /// Re-use of explored space. With placement_surfaces: the problem's
    /// times are the surfaces' (a bound), and each place is chosen when the
    /// object is picked (ProblemBuilder::place_now): the nearest in the
    /// explored space of its container that breaks none of the four
    /// constraints and is no slower than its surface place, else that
    /// place. Without surfaces: the paper's special case (no accessibility
    /// relation, no joint occlusion, every occluder removed where it hides
    /// its cells), put back where it was, after looking; any other scene
    /// is an error naming the relation.
    explored,
  };
  Strategy strategy = Strategy::surfaces;
  double speed = 0.1;        ///< m/s, carrying to the surface and coming back (straight lines)
  double place_time = 0.0;   ///< s to set the object down and let go
  double grid_step = 0.02;   ///< m between candidate positions on a surface
  double clearance = 0.005;  ///< m kept between placed objects, and above the surface
};

const char* to_string(PlacementOptions::Strategy strategy);
/// "surfaces" or "explored"; Error naming the value otherwise.
PlacementOptions::Strategy placement_strategy(const std::string& name);

/// Where one scene object goes after its pick, and the seconds that adds to
/// every grasp of it (per grasp: put back, the arm retraces that grasp).
struct Placement {
  int object = -1;           ///< scene object index
  std::string surface;       ///< placement surface id; "" when in its container (put back, or explored space)
  geometry::Pose pose = geometry::Pose::Identity();
  std::vector<double> seconds;  ///< per grasp of the object (ObjectPicks::grasps)
};

/// Dogar's four constraints (Sec. 7, Fig. 11), one bit each.
enum PlacementViolation : int {
  kPenetratesUnexplored = 1,  ///< the object would fill volume not explored yet
  kOccludesUnexplored = 2,    ///< it would stand between a camera and such volume
  kBlocksUnmoved = 4,         ///< it would be in the way of an object not moved yet
  kCollidesPlaced = 8,        ///< it would meet an object already placed (or still standing, or the statics)
};

/// The state a placement is judged in: the volume not explored yet (cells,
/// each a ball around its centre holding all of it), the cameras that will
/// still look, the swept volumes of picks still to come and what already
/// stands there. Boxes bound shapes (conservative: a box clear of every
/// test is a shape clear of it).
struct PlacementWorld {
  struct Ball {
    geometry::Vec3 centre = geometry::Vec3::Zero();
    double radius = 0.0;
  };
  std::vector<Ball> unexplored;                 ///< cells not seen, each a ball holding all of it
  std::vector<geometry::Vec3> unexplored_samples;  ///< their sample points (the ends of camera rays)
  std::vector<geometry::Vec3> cameras;          ///< lens positions that will still look
  /// Optional (group_samples): runs of unexplored_samples in balls, so that
  /// a box far from a run's rays skips its samples. Empty: every sample.
  struct Group {
    geometry::Vec3 centre = geometry::Vec3::Zero();
    double radius = 0.0;
    std::size_t begin = 0, end = 0;
  };
  std::vector<Group> groups;
  std::vector<geometry::OrientedBox> sweeps;    ///< volumes the picks still to come sweep
  /// With a robot: does the box meet an arm motion still to come? (Empty: no arm.)
  std::function<bool(const geometry::OrientedBox&)> meets_arm;
  /// Objects placed or standing, static parts: exact shapes.
  struct Obstacle {
    std::shared_ptr<const geometry::CollisionShape> shape;
    geometry::Pose pose = geometry::Pose::Identity();
  };
  std::vector<Obstacle> obstacles;
};

/// What the robot has done when it puts `object` down, for a place chosen
/// then (re-use of explored space): indices of ProblemBuilder::scene() and
/// cells().
struct ExploredState {
  int object = -1;             ///< the scene object being put down
  std::vector<bool> explored;  ///< per cell: seen by now (the look behind `object` included)
  std::vector<bool> moved;     ///< per scene object: picked by now (`object` included)
  /// Per scene object: where a moved one stands now (others: ignored).
  std::vector<geometry::Pose> stands;
};

/// Bits of PlacementViolation the object's box `box` breaks in `world`
/// (with `first_only`, only the first found, in the order of the bits: a
/// search for a feasible pose need not pay for the arm's sweep test).
int placement_violations(const PlacementWorld& world, const geometry::OrientedBox& box, bool first_only = false);

/// Fills world.groups with runs of `per_group` consecutive samples (cells'
/// samples are neighbours in cell order, so their balls are small).
void group_samples(PlacementWorld& world, std::size_t per_group = 64);

/// The oriented box bounding `shape` at `pose`.
geometry::OrientedBox bounding_box(const geometry::Shape& shape, const geometry::Pose& pose);

/// Does the segment a-b meet the box (closed)?
bool segment_meets_box(const geometry::Vec3& a, const geometry::Vec3& b, const geometry::OrientedBox& box);

}  // namespace objsearch::builder
