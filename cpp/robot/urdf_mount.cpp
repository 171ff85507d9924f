#include "urdf_mount.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "objsearch/error.hpp"

namespace objsearch::robot::detail {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

XMLElement* robot_of(XMLDocument& doc, const UrdfText& u) {
  if (doc.Parse(u.xml.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(u.source + ": not XML (line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr() + ")");
  XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(u.source + ": no <robot> element: not a URDF");
  return robot;
}

/// A relative mesh filename (no scheme, not absolute) made absolute from
/// the URDF's folder: after the merge, no single folder is "the URDF's".
void absolute_meshes(XMLElement* robot, const std::string& dir) {
  if (dir.empty()) return;
  for (XMLElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
    for (const char* part : {"visual", "collision"})
      for (XMLElement* e = link->FirstChildElement(part); e; e = e->NextSiblingElement(part)) {
        XMLElement* geometry = e->FirstChildElement("geometry");
        XMLElement* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
        const char* file = mesh ? mesh->Attribute("filename") : nullptr;
        if (!file) continue;
        const std::string f = file;
        if (f.find("://") != std::string::npos || fs::path(f).is_absolute()) continue;
        mesh->SetAttribute("filename", (fs::path(dir) / f).lexically_normal().string().c_str());
      }
}

std::set<std::string> names(const XMLElement* robot, const char* tag) {
  std::set<std::string> out;
  for (const XMLElement* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
    if (const char* n = e->Attribute("name")) out.insert(n);
  return out;
}

/// The link no joint has as its child.
std::string root_link(const XMLElement* robot, const std::string& source) {
  std::set<std::string> links = names(robot, "link");
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    if (const XMLElement* c = j->FirstChildElement("child"))
      if (const char* l = c->Attribute("link")) links.erase(l);
  if (links.size() != 1) throw Error(source + ": expected one root link, found " + std::to_string(links.size()));
  return *links.begin();
}

std::string numbers(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(17) << v.x() << ' ' << v.y() << ' ' << v.z();
  return out.str();
}

}  // namespace

UrdfText mount_urdf(const UrdfText& parent, const std::string& at, const UrdfText& child,
                    const geometry::Pose& origin, const std::string& name) {
  XMLDocument pdoc, cdoc;
  XMLElement* probot = robot_of(pdoc, parent);
  XMLElement* crobot = robot_of(cdoc, child);
  if (!names(probot, "link").count(at))
    throw Error(parent.source + ": no link '" + at + "' to mount " + child.source + " on");
  for (const char* tag : {"link", "joint"}) {
    const std::set<std::string> a = names(probot, tag), b = names(crobot, tag);
    std::string both;
    for (const std::string& n : b)
      if (a.count(n)) both += (both.empty() ? "'" : ", '") + n + "'";
    if (!both.empty())
      throw Error("mounting " + child.source + " on " + parent.source + ": both have the " + tag + "(s) " + both +
                  "; rename them in one of the two");
  }
  const std::string root = root_link(crobot, child.source);
  absolute_meshes(probot, parent.dir);
  absolute_meshes(crobot, child.dir);
  for (const XMLElement* e = crobot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "link" || tag == "joint" || tag == "material" || tag == "transmission")
      probot->InsertEndChild(e->DeepClone(&pdoc));
  }
  XMLElement* joint = pdoc.NewElement("joint");
  joint->SetAttribute("name", (root + "_mount_joint").c_str());
  joint->SetAttribute("type", "fixed");
  joint->InsertNewChildElement("parent")->SetAttribute("link", at.c_str());
  joint->InsertNewChildElement("child")->SetAttribute("link", root.c_str());
  XMLElement* o = joint->InsertNewChildElement("origin");
  o->SetAttribute("xyz", numbers(origin.translation()).c_str());
  // URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Vector3d ypr = origin.linear().eulerAngles(2, 1, 0);
  o->SetAttribute("rpy", numbers(Eigen::Vector3d(ypr[2], ypr[1], ypr[0])).c_str());
  probot->InsertEndChild(joint);
  probot->SetAttribute("name", name.c_str());
  tinyxml2::XMLPrinter printer;
  pdoc.Print(&printer);
  return {printer.CStr(), "", child.source + " on " + parent.source};
}

std::vector<std::string> urdf_link_names(const UrdfText& urdf) {
  XMLDocument doc;
  const std::set<std::string> all = names(robot_of(doc, urdf), "link");
  return {all.begin(), all.end()};
}

UrdfText read_urdf_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": URDF file not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = fs::path(path).parent_path().string();
  return {text.str(), dir.empty() ? "." : dir, path};
}

}  // namespace objsearch::robot::detail
