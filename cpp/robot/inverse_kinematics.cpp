// Damped least squares with adaptive damping (Levenberg-Marquardt): a step
// is taken only when it lowers the weighted pose error, else the damping
// grows; joints are clamped into their limits after each step. Random
// restarts (seeded) when an attempt stalls.
#include <cmath>
#include <Eigen/Cholesky>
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

/// The solver on vectors of at most MaxN entries (no heap allocation in
/// the loop for arms up to MaxN joints; Eigen::Dynamic for longer ones).
template <int MaxN>
std::optional<Eigen::VectorXd> solve(const RobotModel& robot, const Pose& target, const Eigen::VectorXd& seed_q,
                                     const IkOptions& options, std::uint64_t rng_seed,
                                     const std::function<bool(const Eigen::VectorXd&)>& accept, IkStats* stats) {
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using Jac = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, MaxN>;
  const int n = robot.dof();
  const Vec lo = robot.lower(), hi = robot.upper();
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
  auto take = [&](const Vec& q) {
    if (stats) ++stats->converged;
    if (!accept || accept(Eigen::VectorXd(q))) return true;
    if (stats) ++stats->rejected;
    return false;
  };

  std::mt19937_64 rng(rng_seed);
  Vec q = seed_q.size() == n ? Vec(seed_q) : Vec(robot.rest());
  robot.clamp_in_place(q);
  Vec q_new(n), step(n);
  Jac jac(6, n), jac_new(6, n), jw(6, n);
  Pose x;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (attempt > 0)
      for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    robot.arm_fk_jacobian(q, x, jac);
    Eigen::Matrix<double, 6, 1> e = pose_error(target, x);
    double c = cost(e);
    double lambda = options.damping;
    bool done = false;
    for (int it = 0; it < options.iterations && !done; ++it) {
      if (converged(e)) {
        if (take(q)) return Eigen::VectorXd(q);
        done = true;
        break;
      }
      // The damped step (J^T J + l^2 I)^-1 J^T e, computed as
      // J^T (J J^T + l^2 I)^-1 e: the same vector, from a 6 x 6 system.
      jw.noalias() = w.asDiagonal() * jac;
      const Eigen::Matrix<double, 6, 6> jjt = jw * jw.transpose();
      const Eigen::Matrix<double, 6, 1> ew = e.cwiseProduct(w);
      bool improved = false;
      // Try the step; on failure damp harder (a few times per iteration).
      for (int tries = 0; tries < 6 && !improved; ++tries) {
        Eigen::Matrix<double, 6, 6> a = jjt;
        a.diagonal().array() += lambda * lambda;
        step.noalias() = jw.transpose() * a.llt().solve(ew);
        q_new = q + step;
        robot.clamp_in_place(q_new);
        robot.arm_fk_jacobian(q_new, x, jac_new);
        const Eigen::Matrix<double, 6, 1> e_new = pose_error(target, x);
        const double c_new = cost(e_new);
        if (c_new < c) {
          q.swap(q_new);
          jac.swap(jac_new);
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
    if (!done && converged(e) && take(q)) return Eigen::VectorXd(q);
  }
  return std::nullopt;
}

}  // namespace

std::optional<Eigen::VectorXd> solve_ik(const RobotModel& robot, const Pose& target_in_arm_base,
                                        const Eigen::VectorXd& seed_q, const IkOptions& options,
                                        std::uint64_t rng_seed,
                                        const std::function<bool(const Eigen::VectorXd&)>& accept, IkStats* stats) {
  if (robot.dof() == 0) return std::nullopt;
  if (robot.dof() <= 12) return solve<12>(robot, target_in_arm_base, seed_q, options, rng_seed, accept, stats);
  return solve<Eigen::Dynamic>(robot, target_in_arm_base, seed_q, options, rng_seed, accept, stats);
}

}  // namespace objsearch::robot
