// Which joints, actuators, sites and bodies of an MJCF model make up the robot, as plain
// structs with defaults (loaded from YAML in one place, load_robot_config). Nothing in planner/
// or the process modules names a robot part except through this configuration, so switching
// robot models means switching this file.
#pragma once

#include <string>
#include <vector>

namespace autoexp::planner {

/// The omni-directional base: three joints (slide x, slide y in world axes, hinge yaw) driven
/// by velocity actuators.
struct BaseConfig {
  std::string joint_x = "base_x";      ///< slide joint along world x
  std::string joint_y = "base_y";      ///< slide joint along world y
  std::string joint_yaw = "base_yaw";  ///< hinge joint about world z
  std::string actuator_x;              ///< velocity actuator of joint_x (ctrl in m/s)
  std::string actuator_y;              ///< velocity actuator of joint_y (ctrl in m/s)
  std::string actuator_yaw;            ///< velocity actuator of joint_yaw (ctrl in rad/s)
  double max_speed = 0.5;              ///< translational speed limit, m/s
  double max_acceleration = 0.6;       ///< translational acceleration limit, m/s²
  double max_yaw_rate = 0.8;           ///< rad/s
  double max_yaw_acceleration = 1.0;   ///< rad/s²
  double position_gain = 3.0;          ///< path-following feedback, (m/s) per m and (rad/s) per rad
};

/// A single position-controlled joint such as the torso lift.
struct JointActuatorConfig {
  std::string joint;     ///< joint name (empty: the robot has none)
  std::string actuator;  ///< position actuator name
};

/// Pan/tilt head with a camera.
struct HeadConfig {
  JointActuatorConfig pan;   ///< hinge about the torso's z axis
  JointActuatorConfig tilt;  ///< hinge about the pan link's y axis (positive looks down)
  std::string camera;        ///< camera looking along the tilt link's +x axis
};

/// A two-finger gripper: finger slide joints (coupled or not) driven by one or more position
/// actuators whose ctrl is the finger opening; ctrl 0 = closed.
struct GripperConfig {
  std::vector<std::string> joints;     ///< finger joints (read to know how far it is open)
  std::vector<std::string> actuators;  ///< position actuators (all get the same ctrl)
  std::vector<std::string> bodies;     ///< finger bodies whose contacts count as "touching"
  double open = 0.045;                 ///< ctrl of each finger when open, m
  double closed = 0.0;                 ///< ctrl of each finger when closing on an object, m
};

/// One arm: a serial chain of position-controlled joints ending in a hand with a TCP site.
struct ArmConfig {
  std::string name;                    ///< "left" / "right"
  std::vector<std::string> joints;     ///< from shoulder to wrist
  std::vector<std::string> actuators;  ///< position actuators, same order as joints
  std::string tcp_site;                ///< tool centre point site (x = approach direction)
  std::string hand_body;               ///< body grasped objects are welded/attached to
  std::string grasp_weld;              ///< inactive weld equality (body1 = hand_body)
  GripperConfig gripper;
  std::vector<double> park;       ///< park/tuck joint values (rad), size of joints
  std::vector<double> carry;      ///< carry joint values (rad), empty = park
  double max_velocity = 1.0;      ///< joint speed limit, rad/s
  double max_acceleration = 2.0;  ///< joint acceleration limit, rad/s²
  double side = 0.0;              ///< +1 left, -1 right: work-space half (thesis 6.2.2)
};

/// The whole robot.
struct RobotConfig {
  std::string root_body = "base_link";  ///< every body in its subtree is "robot"
  BaseConfig base;
  JointActuatorConfig torso;
  HeadConfig head;
  std::vector<ArmConfig> arms;
  bool gravity_compensation = true;  ///< controllers add the bias force to robot joints
};

/// Reads a robot configuration from YAML. Throws std::runtime_error naming the file, line,
/// column and field on malformed input (e.g. "robot.yaml:12:5: arms[0].joints: expected a
/// list of strings").
RobotConfig load_robot_config(const std::string& path);

/// Index of the arm called `name`, or throws std::invalid_argument.
int arm_index(const RobotConfig& config, const std::string& name);

}  // namespace autoexp::planner
