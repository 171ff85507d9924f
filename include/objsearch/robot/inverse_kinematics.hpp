#pragma once
// Inverse kinematics of the arm chain: damped least squares from a seed,
// then seeded random restarts inside the joint limits. Deterministic for a
// seed.
#include <cstdint>
#include <functional>
#include <optional>

#include "objsearch/robot/robot_model.hpp"

namespace objsearch::robot {

struct IkOptions {
  int restarts = 30;                  ///< random seeds tried after the given one
  int iterations = 150;               ///< per attempt
  double position_tolerance = 1e-4;   ///< m
  double orientation_tolerance = 1e-3;  ///< rad
  double damping = 0.05;
};

/// What solve_ik found, for diagnostics.
struct IkStats {
  int converged = 0;  ///< solutions reaching the target
  int rejected = 0;   ///< of those, refused by `accept`
};

/// A configuration within the limits whose tool pose (in the arm base link
/// frame) matches `target` and that `accept` takes (a collision check;
/// none: any), or nothing. The first attempt starts at `seed_q`; the
/// restarts are drawn from `rng_seed`. A solution `accept` refuses counts
/// as a failed attempt, so the restarts look for another branch.
std::optional<Eigen::VectorXd> solve_ik(const RobotModel& robot, const Pose& target_in_arm_base,
                                        const Eigen::VectorXd& seed_q, const IkOptions& options = {},
                                        std::uint64_t rng_seed = 1,
                                        const std::function<bool(const Eigen::VectorXd&)>& accept = {},
                                        IkStats* stats = nullptr);

}  // namespace objsearch::robot
