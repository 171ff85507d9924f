#pragma once
// What objsearch reads from an SRDF (MoveIt's Semantic Robot Description
// Format): planning groups, named group states, end effectors, virtual
// joints and the link pairs whose collisions are disabled. Parsed with
// tinyxml2; elements objsearch does not use are skipped.
#include <map>
#include <string>
#include <vector>

namespace objsearch::robot {

struct Srdf {
  struct Group {
    std::string name;
    std::string base_link, tip_link;  ///< from a `<chain>`, if the group has one
    std::vector<std::string> joints, links, subgroups;
  };
  struct GroupState {
    std::string name, group;
    std::map<std::string, double> values;  ///< joint -> value (first value of multi-DOF joints)
  };
  struct EndEffector {
    std::string name, parent_link, group, parent_group;
  };
  struct VirtualJoint {
    std::string name, type, parent_frame, child_link;  ///< type: fixed, floating or planar
  };
  struct DisabledPair {
    std::string link1, link2, reason;
  };

  std::string source;      ///< file, for messages
  std::string robot_name;
  std::vector<Group> groups;
  std::vector<GroupState> group_states;
  std::vector<EndEffector> end_effectors;
  std::vector<VirtualJoint> virtual_joints;
  std::vector<DisabledPair> disabled_collisions;

  const Group* group(const std::string& name) const;  ///< nullptr when absent
  const GroupState* state(const std::string& name) const;
};

/// Throws objsearch::Error naming the file, the element and the rule (not
/// XML, no `<robot>` root, an element without a required attribute, a value
/// that is not a number).
Srdf parse_srdf(const std::string& xml, const std::string& source = "<srdf>");
Srdf read_srdf(const std::string& path);

}  // namespace objsearch::robot
