// BuildReport -> StepMotions.
#include "objsearch/session/build_motions.hpp"

namespace objsearch::session {

namespace {

JointWaypoints waypoints(const motion::JointPath& path) {
  JointWaypoints out;
  out.reserve(path.size());
  for (const Eigen::VectorXd& q : path) out.emplace_back(q.data(), q.data() + q.size());
  return out;
}

}  // namespace

StepMotions motions_from_report(const builder::BuildReport& report) {
  StepMotions m;
  if (!report.base_paths.empty()) {
    m.keyplaces = report.keyplace_positions.size();
    m.base_paths.reserve(report.base_paths.size());
    for (const auto& path : report.base_paths) {
      std::vector<std::array<double, 2>> p;
      p.reserve(path.size());
      for (const Eigen::Vector2d& v : path) p.push_back({v.x(), v.y()});
      m.base_paths.push_back(std::move(p));
    }
  }
  for (const auto& om : report.pick_motions) {
    PickMotionData d;
    d.object = om.object;
    d.grasp = om.grasp;
    d.base = {om.base.x(), om.base.y(), om.base.z()};
    d.approach = waypoints(om.motion.approach);
    d.retreat = waypoints(om.motion.retreat);
    const Eigen::Matrix4d t = om.motion.object_in_tool.matrix();
    for (int k = 0; k < 16; ++k) d.object_in_tool[k] = t.data()[k];  // column-major
    d.time = om.motion.time;
    m.picks.push_back(std::move(d));
  }
  for (const auto& pl : report.placements) {
    PlacementData d;
    d.object = pl.object;
    d.surface = pl.surface;
    d.pose = pose_array(pl.pose);
    d.seconds = pl.seconds;
    m.placements.push_back(std::move(d));
  }
  return m;
}

PoseArray pose_array(const geometry::Pose& pose) {
  const Eigen::Vector3d t = pose.translation();
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for one rotation
  return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

geometry::Pose pose_from_array(const PoseArray& a) {
  geometry::Pose p = geometry::Pose::Identity();
  p.linear() = Eigen::Quaterniond(a[3], a[4], a[5], a[6]).normalized().toRotationMatrix();
  p.translation() = Eigen::Vector3d(a[0], a[1], a[2]);
  return p;
}

}  // namespace objsearch::session
