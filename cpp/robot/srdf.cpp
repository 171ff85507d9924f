#include "objsearch/robot/srdf.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "objsearch/error.hpp"

namespace objsearch::robot {
namespace {

using tinyxml2::XMLElement;

std::string where(const std::string& source, const XMLElement* e) {
  return source + ": line " + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
}

std::string required(const XMLElement* e, const char* attribute, const std::string& source) {
  const char* v = e->Attribute(attribute);
  if (!v || !*v) throw Error(where(source, e) + ": needs a non-empty '" + attribute + "' attribute");
  return v;
}

std::string optional(const XMLElement* e, const char* attribute) {
  const char* v = e->Attribute(attribute);
  return v ? v : "";
}

double number(const XMLElement* e, const std::string& text, const std::string& source) {
  std::istringstream in(text);
  double v;
  if (!(in >> v)) throw Error(where(source, e) + ": value '" + text + "' is not a number");
  return v;
}

Srdf::Group read_group(const XMLElement* g, const std::string& source) {
  Srdf::Group group;
  group.name = required(g, "name", source);
  for (const XMLElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "chain") {
      group.base_link = required(c, "base_link", source);
      group.tip_link = required(c, "tip_link", source);
    } else if (tag == "joint") {
      group.joints.push_back(required(c, "name", source));
    } else if (tag == "link") {
      group.links.push_back(required(c, "name", source));
    } else if (tag == "group") {
      group.subgroups.push_back(required(c, "name", source));
    }
  }
  return group;
}

Srdf::GroupState read_state(const XMLElement* s, const std::string& source) {
  Srdf::GroupState state;
  state.name = required(s, "name", source);
  state.group = required(s, "group", source);
  for (const XMLElement* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string value = required(j, "value", source);
    state.values[required(j, "name", source)] = number(j, value, source);  // multi-DOF: the first value
  }
  return state;
}

}  // namespace

const Srdf::Group* Srdf::group(const std::string& name) const {
  for (const Group& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

const Srdf::GroupState* Srdf::state(const std::string& name) const {
  for (const GroupState& s : group_states)
    if (s.name == name) return &s;
  return nullptr;
}

Srdf parse_srdf(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(source + ": not XML: " + std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "robot")
    throw Error(source + ": the root element is not <robot> (an SRDF starts with <robot name=...>)");
  Srdf srdf;
  srdf.source = source;
  srdf.robot_name = optional(root, "name");
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "group") {
      srdf.groups.push_back(read_group(e, source));
    } else if (tag == "group_state") {
      srdf.group_states.push_back(read_state(e, source));
    } else if (tag == "end_effector") {
      srdf.end_effectors.push_back({required(e, "name", source), required(e, "parent_link", source),
                                    required(e, "group", source), optional(e, "parent_group")});
    } else if (tag == "virtual_joint") {
      Srdf::VirtualJoint v{required(e, "name", source), required(e, "type", source),
                           required(e, "parent_frame", source), required(e, "child_link", source)};
      if (v.type != "fixed" && v.type != "floating" && v.type != "planar")
        throw Error(where(source, e) + ": type must be fixed, floating or planar, not '" + v.type + "'");
      srdf.virtual_joints.push_back(v);
    } else if (tag == "disable_collisions") {
      srdf.disabled_collisions.push_back(
          {required(e, "link1", source), required(e, "link2", source), optional(e, "reason")});
    }
  }
  return srdf;
}

Srdf read_srdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": SRDF file not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  return parse_srdf(text.str(), path);
}

}  // namespace objsearch::robot
