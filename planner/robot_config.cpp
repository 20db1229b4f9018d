// YAML loading of RobotConfig with file:line:column errors for every malformed field.
#include "planner/robot_config.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>

namespace autoexp::planner {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    const YAML::Mark mark = node.Mark();
    throw std::runtime_error(
        fmt::format("{}:{}:{}: {}: {}", path_, mark.line + 1, mark.column + 1, field, what));
  }

  // Rejects keys that are not in `known`, so typos do not silently fall back to defaults.
  void check_keys(const YAML::Node& map, const std::string& field,
                  const std::set<std::string>& known) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping");
    for (const auto& item : map) {
      const auto key = item.first.as<std::string>();
      if (!known.count(key)) fail(item.first, field + "." + key, "unknown field");
    }
  }

  void read(const YAML::Node& map, const char* key, const std::string& field,
            std::string& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    if (!node.IsScalar()) fail(node, field + "." + key, "expected a string");
    out = node.as<std::string>();
  }

  void read(const YAML::Node& map, const char* key, const std::string& field, double& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    try {
      out = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, field + "." + key, "expected a number");
    }
  }

  void read(const YAML::Node& map, const char* key, const std::string& field, bool& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    try {
      out = node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(node, field + "." + key, "expected true or false");
    }
  }

  void read(const YAML::Node& map, const char* key, const std::string& field,
            std::vector<std::string>& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    if (!node.IsSequence()) fail(node, field + "." + key, "expected a list of strings");
    out.clear();
    for (const auto& item : node) {
      if (!item.IsScalar()) fail(item, field + "." + key, "expected a list of strings");
      out.push_back(item.as<std::string>());
    }
  }

  void read(const YAML::Node& map, const char* key, const std::string& field,
            std::vector<double>& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    if (!node.IsSequence()) fail(node, field + "." + key, "expected a list of numbers");
    out.clear();
    for (const auto& item : node) {
      try {
        out.push_back(item.as<double>());
      } catch (const YAML::Exception&) {
        fail(item, field + "." + key, "expected a list of numbers");
      }
    }
  }

  void read(const YAML::Node& map, const char* key, const std::string& field,
            JointActuatorConfig& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    const std::string sub = field + "." + key;
    check_keys(node, sub, {"joint", "actuator"});
    read(node, "joint", sub, out.joint);
    read(node, "actuator", sub, out.actuator);
  }

 private:
  std::string path_;
};

}  // namespace

RobotConfig load_robot_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(fmt::format("{}: cannot read the file", path));
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(
        fmt::format("{}:{}:{}: {}", path, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  Reader r(path);
  RobotConfig config;
  r.check_keys(root, "robot",
               {"root_body", "base", "torso", "head", "arms", "gravity_compensation"});
  r.read(root, "root_body", "robot", config.root_body);
  r.read(root, "gravity_compensation", "robot", config.gravity_compensation);
  r.read(root, "torso", "robot", config.torso);

  if (const YAML::Node base = root["base"]) {
    r.check_keys(
        base, "base",
        {"joint_x", "joint_y", "joint_yaw", "actuator_x", "actuator_y", "actuator_yaw", "max_speed",
         "max_acceleration", "max_yaw_rate", "max_yaw_acceleration", "position_gain"});
    BaseConfig& b = config.base;
    r.read(base, "joint_x", "base", b.joint_x);
    r.read(base, "joint_y", "base", b.joint_y);
    r.read(base, "joint_yaw", "base", b.joint_yaw);
    r.read(base, "actuator_x", "base", b.actuator_x);
    r.read(base, "actuator_y", "base", b.actuator_y);
    r.read(base, "actuator_yaw", "base", b.actuator_yaw);
    r.read(base, "max_speed", "base", b.max_speed);
    r.read(base, "max_acceleration", "base", b.max_acceleration);
    r.read(base, "max_yaw_rate", "base", b.max_yaw_rate);
    r.read(base, "max_yaw_acceleration", "base", b.max_yaw_acceleration);
    r.read(base, "position_gain", "base", b.position_gain);
  }
  if (const YAML::Node head = root["head"]) {
    r.check_keys(head, "head", {"pan", "tilt", "camera"});
    r.read(head, "pan", "head", config.head.pan);
    r.read(head, "tilt", "head", config.head.tilt);
    r.read(head, "camera", "head", config.head.camera);
  }
  if (const YAML::Node arms = root["arms"]) {
    if (!arms.IsSequence()) r.fail(arms, "arms", "expected a list of arms");
    for (std::size_t i = 0; i < arms.size(); ++i) {
      const YAML::Node a = arms[i];
      const std::string field = fmt::format("arms[{}]", i);
      r.check_keys(a, field,
                   {"name", "joints", "actuators", "tcp_site", "hand_body", "grasp_weld", "gripper",
                    "park", "carry", "max_velocity", "max_acceleration", "side"});
      ArmConfig arm;
      r.read(a, "name", field, arm.name);
      r.read(a, "joints", field, arm.joints);
      r.read(a, "actuators", field, arm.actuators);
      r.read(a, "tcp_site", field, arm.tcp_site);
      r.read(a, "hand_body", field, arm.hand_body);
      r.read(a, "grasp_weld", field, arm.grasp_weld);
      r.read(a, "park", field, arm.park);
      r.read(a, "carry", field, arm.carry);
      r.read(a, "max_velocity", field, arm.max_velocity);
      r.read(a, "max_acceleration", field, arm.max_acceleration);
      r.read(a, "side", field, arm.side);
      if (const YAML::Node g = a["gripper"]) {
        const std::string gf = field + ".gripper";
        r.check_keys(g, gf, {"joints", "actuators", "bodies", "open", "closed"});
        r.read(g, "joints", gf, arm.gripper.joints);
        r.read(g, "actuators", gf, arm.gripper.actuators);
        r.read(g, "bodies", gf, arm.gripper.bodies);
        r.read(g, "open", gf, arm.gripper.open);
        r.read(g, "closed", gf, arm.gripper.closed);
      }
      if (arm.name.empty()) r.fail(a, field + ".name", "missing");
      if (arm.joints.empty()) r.fail(a, field + ".joints", "missing");
      if (arm.actuators.size() != arm.joints.size())
        r.fail(a, field + ".actuators", "expected one actuator per joint");
      if (!arm.park.empty() && arm.park.size() != arm.joints.size())
        r.fail(a, field + ".park", "expected one value per joint");
      if (!arm.carry.empty() && arm.carry.size() != arm.joints.size())
        r.fail(a, field + ".carry", "expected one value per joint");
      if (!arm.gripper.joints.empty() && arm.gripper.actuators.empty())
        r.fail(a, field + ".gripper.actuators", "expected at least one actuator");
      config.arms.push_back(std::move(arm));
    }
  }
  return config;
}

int arm_index(const RobotConfig& config, const std::string& name) {
  for (std::size_t i = 0; i < config.arms.size(); ++i)
    if (config.arms[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument(fmt::format("the robot has no arm named '{}'", name));
}

}  // namespace autoexp::planner
