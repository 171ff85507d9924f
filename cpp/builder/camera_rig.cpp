// What the robot can do with its camera (perception::CameraRig), read off
// its model: the lens height at rest, the heights a torso lift reaches, the
// elevations a head tilt reaches, and the speeds.
#include <cmath>

#include "stages.hpp"

namespace objsearch::builder::detail {

namespace {

/// The world direction of joint j's axis at configuration q (base at the origin).
Vec3 joint_axis_world(const robot::RobotModel& robot, const std::vector<geometry::Pose>& poses, int j) {
  const robot::RobotJoint& jt = robot.joints()[j];
  return (poses[jt.parent_link] * jt.origin).linear() * jt.axis;
}

bool is_ancestor(const robot::RobotModel& robot, int joint, int link) {
  for (int l = link; robot.links()[l].parent_joint >= 0; l = robot.joints()[robot.links()[l].parent_joint].parent_link)
    if (robot.links()[l].parent_joint == joint) return true;
  return false;
}

}  // namespace

double footprint_radius(const robot::RobotModel& robot) {
  std::vector<geometry::Pose> poses;
  robot.link_poses(Eigen::Vector3d::Zero(), robot.rest(), poses);
  double r = 0.0;
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const auto& link = robot.links()[l];
    for (std::size_t s = 0; s < link.shapes.size(); ++s) {
      // The shape's vertices (primitives tessellated: a cylinder's lie on
      // its circles), so a round base counts its radius, not its box's.
      const geometry::Pose pose = poses[l] * link.shape_poses[s];
      for (const Vec3& v : link.shapes[s].triangles().vertices) {
        const Vec3 w = pose * v;
        r = std::max(r, std::hypot(w.x(), w.y()));
      }
    }
  }
  return r;
}

perception::CameraRig camera_rig(const robot::RobotModel& robot) {
  perception::CameraRig rig;
  if (robot.camera_link() < 0) return rig;
  std::vector<geometry::Pose> poses;
  const Eigen::VectorXd& q = robot.rest();
  robot.link_poses(Eigen::Vector3d::Zero(), q, poses);
  const geometry::Pose& cam = poses[robot.camera_link()];
  rig.rest_height = rig.min_height = rig.max_height = cam.translation().z();
  const Vec3 optical = cam.linear() * robot.camera_axis();
  const double elevation = std::asin(std::clamp(optical.z(), -1.0, 1.0));
  rig.min_elevation = rig.max_elevation = elevation;
  const int torso = robot.torso_joint();
  if (torso >= 0 && is_ancestor(robot, torso, robot.camera_link())) {
    const robot::RobotJoint& t = robot.joints()[torso];
    const double at = robot.joint_value_at(torso, q), up = joint_axis_world(robot, poses, torso).z();
    const double a = rig.rest_height + (t.lower - at) * up, b = rig.rest_height + (t.upper - at) * up;
    rig.min_height = std::min(a, b);
    rig.max_height = std::max(a, b);
  }
  const int tilt = robot.head_tilt_joint();
  if (tilt >= 0 && is_ancestor(robot, tilt, robot.camera_link())) {
    // Turning the tilt joint by d changes the optical axis' elevation by
    // about +-d: the sign is that of (axis x optical).z.
    const robot::RobotJoint& t = robot.joints()[tilt];
    const double at = robot.joint_value_at(tilt, q);
    const double sign = joint_axis_world(robot, poses, tilt).cross(optical).z() >= 0 ? 1.0 : -1.0;
    const double a = elevation + sign * (t.lower - at), b = elevation + sign * (t.upper - at);
    rig.head = true;
    rig.min_elevation = std::max(-M_PI / 2, std::min(a, b));
    rig.max_elevation = std::min(M_PI / 2, std::max(a, b));
  }
  rig.head_speed = robot.speeds().head;
  rig.torso_speed = robot.speeds().torso;
  rig.base_speed = robot.speeds().base;
  if (robot.fixed_base()) rig.max_step_back = 0.0;
  return rig;
}

}  // namespace objsearch::builder::detail
