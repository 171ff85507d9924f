#pragma once
// The objects of the scene as the robot now knows it: known objects as
// corrected (moved, missing), then those revealed. Internal to the builder.
#include <string>
#include <vector>

#include "objsearch/geometry/scene.hpp"

namespace objsearch::builder::detail {

/// Error unless `o` stands above the robot's height or over a static part's
/// footprint: the kept key-places and base motions never planned around an
/// object on the floor. `what` starts the message.
void check_on_floor(const geometry::Scene& scene, const geometry::MovableObject& o, const std::string& what);

/// `known`, then `revealed`, with `corrections` applied (a moved object in
/// its place, a missing one left out). Error naming the object and why for
/// a correction that does not fit (ProblemBuilder::set_corrections).
std::vector<geometry::MovableObject> corrected_objects(const geometry::Scene& scene,
                                                       const std::vector<geometry::MovableObject>& known,
                                                       const std::vector<geometry::MovableObject>& hidden,
                                                       const std::vector<geometry::MovableObject>& revealed,
                                                       const std::vector<geometry::ObjectCorrection>& corrections);

}  // namespace objsearch::builder::detail
