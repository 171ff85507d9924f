// Damped least squares with adaptive damping (Levenberg-Marquardt): a step
// is taken only when it lowers the weighted pose error, else the damping
// grows; joints are clamped into their limits after each step. Random
// restarts (seeded) when an attempt stalls.
#include <cmath>
#include <random>

#include "objsearch/robot/inverse_kinematics.hpp"

namespace objsearch::robot {

namespace {

/// Position error and rotation error (angle-axis of target * current^-1,
/// in the arm base frame): the twist that closes the gap.
Eigen::Matrix<double, 6, 1> pose_error(const Pose& target, const Pose& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

}  // namespace

std::optional<Eigen::VectorXd> solve_ik(const RobotModel& robot, const Pose& target_in_arm_base,
                                        const Eigen::VectorXd& seed_q, const IkOptions& options,
                                        std::uint64_t rng_seed,
                                        const std::function<bool(const Eigen::VectorXd&)>& accept, IkStats* stats) {
  const int n = robot.dof();
  if (n == 0) return std::nullopt;
  const Eigen::VectorXd lo = robot.lower(), hi = robot.upper();
  // Rotation errors weigh as if at this lever arm (m), so that a radian and
  // a metre are comparable for an arm about a metre long.
  const double rot_weight = 0.3;
  Eigen::Matrix<double, 6, 1> w;
  w << 1, 1, 1, rot_weight, rot_weight, rot_weight;

  auto converged = [&](const Eigen::Matrix<double, 6, 1>& e) {
    return e.head<3>().norm() <= options.position_tolerance && e.tail<3>().norm() <= options.orientation_tolerance;
  };
  auto cost = [&](const Eigen::Matrix<double, 6, 1>& e) { return e.cwiseProduct(w).squaredNorm(); };
  // A converged q the caller takes ends the search; one it refuses ends
  // this attempt.
  auto take = [&](const Eigen::VectorXd& q) {
    if (stats) ++stats->converged;
    if (!accept || accept(q)) return true;
    if (stats) ++stats->rejected;
    return false;
  };

  std::mt19937_64 rng(rng_seed);
  Eigen::VectorXd q = robot.clamp(seed_q.size() == n ? seed_q : robot.rest());
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (attempt > 0)
      for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    Eigen::Matrix<double, 6, 1> e = pose_error(target_in_arm_base, robot.arm_fk(q));
    double c = cost(e);
    double lambda = options.damping;
    bool done = false;
    for (int it = 0; it < options.iterations && !done; ++it) {
      if (converged(e)) {
        if (take(q)) return q;
        done = true;
        break;
      }
      const Eigen::Matrix<double, 6, Eigen::Dynamic> jw = w.asDiagonal() * robot.arm_jacobian(q);
      const Eigen::MatrixXd jtj = jw.transpose() * jw;
      const Eigen::VectorXd g = jw.transpose() * e.cwiseProduct(w);
      bool improved = false;
      // Try the step; on failure damp harder (a few times per iteration).
      for (int tries = 0; tries < 6 && !improved; ++tries) {
        Eigen::MatrixXd a = jtj;
        a.diagonal().array() += lambda * lambda;
        const Eigen::VectorXd step = a.ldlt().solve(g);
        const Eigen::VectorXd q_new = robot.clamp(q + step);
        const Eigen::Matrix<double, 6, 1> e_new = pose_error(target_in_arm_base, robot.arm_fk(q_new));
        const double c_new = cost(e_new);
        if (c_new < c) {
          q = q_new;
          e = e_new;
          c = c_new;
          lambda = std::max(lambda * 0.5, 1e-6);
          improved = true;
        } else {
          lambda *= 4.0;
        }
      }
      if (!improved) break;  // stalled (a local minimum or a limit): restart
    }
    if (!done && converged(e) && take(q)) return q;
  }
  return std::nullopt;
}

}  // namespace objsearch::robot
