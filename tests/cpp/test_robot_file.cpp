// Robot files (objsearch.robot/1): the default robot's file describes the
// built-in robot, a file written and read back is the same, every error
// names the file, the line and the field; an arm mounted on the built-in
// base and given the built-in gripper moves as the parts composed by hand;
// SRDF reading and its scope on a mounted arm.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "objsearch/error.hpp"
#include "objsearch/robot/robot_file.hpp"
#include "objsearch/robot/srdf.hpp"

using namespace objsearch;
using namespace objsearch::robot;
using geometry::Pose;
using geometry::Vec3;

namespace {

namespace fs = std::filesystem;

/// A folder of its own for each test's files.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / ("objsearch_robot_file_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

// A two-joint arm whose root is "plate", ending at a bare flange.
const char* kArm = R"(<?xml version="1.0"?>
<robot name="twolink">
  <link name="plate"><collision><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision></link>
  <joint name="pan" type="revolute"><parent link="plate"/><child link="upper"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="upper"><collision><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.3"/></geometry></collision></link>
  <joint name="lift" type="revolute"><parent link="upper"/><child link="flange"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="flange"/>
</robot>)";

const char* kArmSrdf = R"(<?xml version="1.0"?>
<robot name="twolink">
  <group name="arm"><chain base_link="plate" tip_link="flange"/></group>
  <group_state name="home" group="arm"><joint name="pan" value="0.5"/><joint name="lift" value="-1.0"/></group_state>
  <end_effector name="hand" parent_link="flange" group="arm"/>
  <virtual_joint name="fixed_base" type="fixed" parent_frame="world" child_link="plate"/>
  <disable_collisions link1="plate" link2="upper" reason="Adjacent"/>
</robot>)";

void check_pose(const Pose& actual, const Pose& expected, double tol = 1e-9) {
  INFO("actual\n" << actual.matrix() << "\nexpected\n" << expected.matrix());
  CHECK((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < tol);
}

}  // namespace

TEST_CASE("data/robots/objsearch_mm.yaml describes the built-in default robot", "[robot_file]") {
  const RobotFile f = read_robot_file(OBJSEARCH_DATA_DIR "/robots/objsearch_mm.yaml");
  const RobotModel a = load_robot(f), b = RobotModel::default_robot();
  REQUIRE(a.dof() == b.dof());
  CHECK(a.arm_joint_names() == b.arm_joint_names());
  CHECK((a.rest() - b.rest()).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(a.links()[a.tool_link()].name == b.links()[b.tool_link()].name);
  CHECK(a.camera_link() == b.camera_link());
  CHECK(a.head_pan_joint() == b.head_pan_joint());
  CHECK(a.head_tilt_joint() == b.head_tilt_joint());
  CHECK(a.torso_joint() == b.torso_joint());
  CHECK(a.gripper_opening() == b.gripper_opening());
  CHECK(a.speeds().joint == Approx(b.speeds().joint));
  CHECK(a.speeds().prismatic == b.speeds().prismatic);
  CHECK(a.speeds().base == b.speeds().base);
  for (const Eigen::VectorXd& q : {a.rest(), Eigen::VectorXd(Eigen::VectorXd::Constant(a.dof(), 0.3))})
    check_pose(a.tool_pose(Eigen::Vector3d(1, 2, 0.5), q), b.tool_pose(Eigen::Vector3d(1, 2, 0.5), q));
}

TEST_CASE("a robot file written and read back is the same", "[robot_file]") {
  TempDir dir("round_trip");
  const std::string arm = dir.write("arm.urdf", kArm), srdf = dir.write("arm.srdf", kArmSrdf);
  const std::string text = R"(format: objsearch.robot/1
urdf: arm.urdf
srdf: arm.srdf
group: arm
mount: {base: objsearch_base, xyz: [0.01, 0, 0.02], rpy: [0, 0, 90]}
gripper: {urdf: objsearch_gripper, at: flange, rpy: [0, 90, 0]}
tool_offset: {xyz: [0, 0, 0.01]}
camera_axis: [0, 0, 1]
rest: {state: home, joints: {mobile_torso_lift_joint: 0.5}}
grasp: {approach_axis: -x, closing_axis: z, opening: 0.1}
speeds: {joint: 0.4, prismatic: 0.1, base: 0.3, head: 0.9, torso: 0.08}
meshes: convex
hull_vertices: 24
)";
  const RobotFile a = read_robot_file(dir.write("bot.yaml", text));
  // Built-in base: its frames and joints fill what the file leaves out.
  CHECK(a.mount.at == "mobile_arm_mount");
  CHECK(a.options.camera_link == "mobile_head_camera");
  CHECK(a.options.torso_joint == "mobile_torso_lift_joint");
  const std::string out = (dir.path / "again.yaml").string();
  write_robot_file(a, out);
  const RobotFile b = read_robot_file(out);
  CHECK(b.urdf == a.urdf);
  CHECK(b.options.srdf == a.options.srdf);
  CHECK(b.options.group == "arm");
  CHECK(b.mount.urdf == "objsearch_base");
  CHECK(b.mount.at == a.mount.at);
  CHECK(b.mount.origin.isApprox(a.mount.origin, 1e-12));
  CHECK(b.gripper.urdf == "objsearch_gripper");
  CHECK(b.gripper.at == "flange");
  CHECK(b.gripper.origin.isApprox(a.gripper.origin, 1e-12));
  CHECK(b.options.tool_offset.isApprox(a.options.tool_offset, 1e-12));
  CHECK(b.options.camera_axis.isApprox(Vec3::UnitZ()));
  CHECK(b.options.rest_state == "home");
  CHECK(b.options.joint_values == a.options.joint_values);
  CHECK(b.options.approach_axis.isApprox(-Vec3::UnitX()));
  CHECK(b.options.closing_axis.isApprox(Vec3::UnitZ()));
  CHECK(b.options.gripper_opening == 0.1);
  CHECK(b.options.speeds.given);
  CHECK(b.options.speeds.torso == 0.08);
  CHECK(b.options.speeds.head == 0.9);
  CHECK(b.options.convex_meshes);
  CHECK(b.options.hull_vertices == 24);
  CHECK(b.options.load_meshes);
  // Writing what was read back gives the same text.
  CHECK(robot_file_text(b) == robot_file_text(a));
  // And the robot is the same robot.
  const RobotModel ra = load_robot(a), rb = load_robot(b);
  CHECK(ra.arm_joint_names() == rb.arm_joint_names());
  check_pose(ra.tool_pose(Eigen::Vector3d(0.5, 0, 1), ra.rest()), rb.tool_pose(Eigen::Vector3d(0.5, 0, 1), rb.rest()));
  // Nothing is left beside the file.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path)) files += e.path().filename().string().rfind(".again", 0) == 0;
  CHECK(files == 0);
}

TEST_CASE("an arm on the built-in base with the built-in gripper moves as its parts composed by hand",
          "[robot_file]") {
  TempDir dir("mount");
  dir.write("arm.urdf", kArm);
  dir.write("arm.srdf", kArmSrdf);
  const std::string file = dir.write("twolink_mobile.yaml", R"(format: objsearch.robot/1
urdf: arm.urdf
srdf: arm.srdf
mount: {base: objsearch_base, rpy: [0, 0, 90]}
gripper: {urdf: objsearch_gripper, at: flange, rpy: [0, 90, 0]}
rest: {state: home, joints: {mobile_torso_lift_joint: 0.3}}
)");
  const RobotModel r = load_robot(read_robot_file(file));
  CHECK(r.name() == "twolink_mobile");
  // The chain from the floor: the torso, then the arm's two joints.
  REQUIRE(r.arm_joint_names() == std::vector<std::string>{"mobile_torso_lift_joint", "pan", "lift"});
  CHECK(r.links()[r.tool_link()].name == "gripper_tool");
  CHECK(r.links()[r.camera_link()].name == "mobile_head_camera");
  CHECK(r.gripper_opening() == 0.18);
  CHECK(r.rest()[0] == 0.3);
  CHECK(r.rest()[1] == 0.5);  // the SRDF's state
  CHECK(r.rest()[2] == -1.0);
  // The SRDF's fixed virtual joint does not pin a mounted arm: its base is
  // the mount.
  CHECK_FALSE(r.fixed_base());
  // Its pairs decide among the arm's links only.
  CHECK(r.srdf_decides(r.link_index("plate"), r.link_index("upper")));
  CHECK_FALSE(r.srdf_decides(r.link_index("plate"), r.link_index("mobile_base_link")));
  CHECK_FALSE(r.srdf_decides(r.link_index("upper"), r.link_index("gripper_base")));
  // By hand: the pedestal on the carriage at (0.05, 0, 0.22 + torso), the
  // mount 0.10 above it, the arm turned 90 deg; plate -> flange: up 0.05,
  // Rz(pan), 0.3 along x, Ry(lift); the gripper Ry(90 deg), its tool 0.08
  // along its z.
  Eigen::VectorXd q(3);
  q << 0.4, 0.7, -0.2;
  auto tr = [](double x, double y, double z) { return Pose(Eigen::Translation3d(x, y, z)); };
  auto rz = [](double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitZ())); };
  auto ry = [](double a) { return Pose(Eigen::AngleAxisd(a, Vec3::UnitY())); };
  const Pose expected = tr(0.05, 0, 0.22 + 0.4 + 0.10) * rz(M_PI / 2) * tr(0, 0, 0.05) * rz(0.7) * tr(0.3, 0, 0) *
                        ry(-0.2) * ry(M_PI / 2) * tr(0, 0, 0.08);
  check_pose(r.tool_pose(Eigen::Vector3d::Zero(), q), expected);
}

TEST_CASE("robot file errors name the file, the line and the field", "[robot_file]") {
  TempDir dir("errors");
  dir.write("arm.urdf", kArm);
  dir.write("arm.srdf", kArmSrdf);
  auto fails = [&](const std::string& text, std::vector<std::string> parts) {
    const std::string path = dir.write("bad.yaml", text);
    INFO(text);
    try {
      (void)load_robot(read_robot_file(path));
      FAIL("no error");
    } catch (const Error& e) {
      const std::string msg = e.what();
      CHECK_THAT(msg, Catch::Contains(path));
      for (const std::string& p : parts) CHECK_THAT(msg, Catch::Contains(p));
    }
  };
  const std::string head = "format: objsearch.robot/1\nurdf: arm.urdf\n";
  fails("format: objsearch.robot/2\nurdf: arm.urdf\n", {":1:", "format", "objsearch.robot/1"});
  fails("format: objsearch.robot/1\n", {"urdf"});
  fails(head + "colour: red\n", {":3:", "colour", "unknown key", "tool_frame"});
  fails("format: objsearch.robot/1\nurdf: nowhere.urdf\n", {":2:", "urdf", "nowhere.urdf"});
  fails(head + "srdf: missing.srdf\n", {":3:", "srdf", "missing.srdf"});
  fails(head + "group: arm\n", {"group", "needs an srdf"});
  fails(head + "rest: {state: home}\n", {"rest.state", "needs an srdf"});
  fails(head + "rest: {joints: [1, 2]}\n", {":3:", "rest.joints", "map"});
  fails(head + "rest: {joints: {pan: fast}}\n", {":3:", "rest.joints.pan"});
  fails(head + "camera_axis: w\n", {":3:", "camera_axis", "x, y, z"});
  fails(head + "grasp: {approach_axis: z, closing_axis: z}\n", {":3:", "grasp", "right angles"});
  fails(head + "grasp: {opening: -0.1}\n", {":3:", "grasp.opening", "positive"});
  fails(head + "speeds: {joint: 0}\n", {":3:", "speeds.joint", "positive"});
  fails(head + "speeds: {joint: '1'}\n", {":3:", "speeds.joint", "quoted"});
  fails(head + "meshes: sometimes\n", {":3:", "meshes", "convex"});
  fails(head + "meshes: convex\nhull_vertices: 6\n", {":4:", "hull_vertices", ">= 8"});
  fails(head + "meshes: convex\nhull_vertices: 20.5\n", {":4:", "hull_vertices", "whole number"});
  fails(head + "hull_vertices: 32\n", {":3:", "hull_vertices", "meshes: convex"});
  fails(head + "tool_offset: {xyz: [0, 0]}\n", {":3:", "tool_offset.xyz"});
  fails(head + "mount: {base: other.urdf}\n", {":3:", "mount.base", "other.urdf"});
  fails(head + "gripper: {urdf: objsearch_gripper}\n", {":3:", "gripper.at", "flange"});
  // Errors found while building the robot still name the robot file.
  fails(head + "gripper: {urdf: objsearch_gripper, at: hand}\n", {"no link 'hand'"});
  fails(head + "tool_frame: claw\n", {"'claw'"});
  fails(head + "head: {pan: neck}\n", {"head pan joint 'neck'", "not a joint"});
  fails(head + "torso: pan\n", {"torso joint 'pan'", "prismatic"});
  // An arm whose link names clash with the base's.
  std::string clash = kArm;
  clash.replace(clash.find("\"upper\""), 7, "\"mobile_mast_link\"");
  clash.replace(clash.find("\"upper\""), 7, "\"mobile_mast_link\"");
  clash.replace(clash.find("\"upper\""), 7, "\"mobile_mast_link\"");
  dir.write("clash.urdf", clash);
  fails("format: objsearch.robot/1\nurdf: clash.urdf\nmount: {base: objsearch_base}\n", {"mobile_mast_link", "both"});
  // Not YAML.
  fails("format: [objsearch\n", {"not YAML"});
}

TEST_CASE("SRDF: what is read, and the errors", "[robot_file]") {
  const Srdf s = parse_srdf(kArmSrdf, "arm.srdf");
  CHECK(s.robot_name == "twolink");
  REQUIRE(s.groups.size() == 1);
  CHECK(s.groups[0].base_link == "plate");
  CHECK(s.groups[0].tip_link == "flange");
  REQUIRE(s.state("home") != nullptr);
  CHECK(s.state("home")->values.at("lift") == -1.0);
  CHECK(s.state("none") == nullptr);
  REQUIRE(s.end_effectors.size() == 1);
  CHECK(s.end_effectors[0].parent_link == "flange");
  REQUIRE(s.virtual_joints.size() == 1);
  CHECK(s.virtual_joints[0].type == "fixed");
  REQUIRE(s.disabled_collisions.size() == 1);
  CHECK(s.disabled_collisions[0].reason == "Adjacent");
  CHECK_THROWS_WITH(parse_srdf("<robot", "x.srdf"), Catch::Contains("x.srdf"));
  CHECK_THROWS_WITH(parse_srdf("<robat/>", "x.srdf"), Catch::Contains("x.srdf") && Catch::Contains("<robot>"));
  CHECK_THROWS_WITH(parse_srdf("<robot><disable_collisions link1='a'/></robot>", "x.srdf"),
                    Catch::Contains("x.srdf: line 1") && Catch::Contains("link2"));
  CHECK_THROWS_WITH(
      parse_srdf("<robot><group_state name='s' group='g'><joint name='j' value='up'/></group_state></robot>", "x.srdf"),
      Catch::Contains("'up'") && Catch::Contains("not a number"));
  // A disabled pair naming a link the URDF lacks.
  TempDir dir("srdf");
  dir.write("arm.urdf", kArm);
  std::string bad = kArmSrdf;
  bad.replace(bad.find("link2=\"upper\""), 13, "link2=\"elbow\"");
  dir.write("arm.srdf", bad);
  CHECK_THROWS_WITH(load_robot(read_robot_file(dir.write("r.yaml", "format: objsearch.robot/1\nurdf: arm.urdf\nsrdf: arm.srdf\n"))),
                    Catch::Contains("'elbow'"));
}
