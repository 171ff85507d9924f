#pragma once
// The motions a build keeps (BuildReport::base_paths, pick_motions), as the
// plain data a SearchSession hands out with each action. In objsearch::scene
// (it reads the builder's report); the session itself is in objsearch::core.
#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/session/search_session.hpp"

namespace objsearch::session {

/// The report's base paths (K x K, key-places a < b filled) and, with a
/// robot, its pick motions (base pose, approach and retreat waypoints,
/// object in tool). Empty for a report without motions.
StepMotions motions_from_report(const builder::BuildReport& report);

/// A pose as the session's x, y, z, qw, qx, qy, qz (w >= 0), and back.
PoseArray pose_array(const geometry::Pose& pose);
geometry::Pose pose_from_array(const PoseArray& pose);

}  // namespace objsearch::session
