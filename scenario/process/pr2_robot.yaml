# Robot configuration of the PR2-like robot in scenario/models/robot.xml (names from
# scenario/models/README.md): which joints, actuators, sites and bodies the embodiment
# (planner/ and the process modules) drives; the park pose is the world's park_pose()
# (scenario/world/world.h). Angles in rad, lengths in m, speeds per second.
root_body: base_link
gravity_compensation: true
base:
  joint_x: base_x_joint
  joint_y: base_y_joint
  joint_yaw: base_yaw_joint
  actuator_x: base_x_joint
  actuator_y: base_y_joint
  actuator_yaw: base_yaw_joint
  max_speed: 0.5
  max_acceleration: 0.5
  max_yaw_rate: 0.8
  max_yaw_acceleration: 0.8
  position_gain: 4.0
torso: {joint: torso_lift_joint, actuator: torso_lift_joint}
head:
  pan: {joint: head_pan_joint, actuator: head_pan_joint}
  tilt: {joint: head_tilt_joint, actuator: head_tilt_joint}
  camera: head_camera
arms:
  - name: left
    side: 1
    joints: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint,
             l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
    actuators: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint,
                l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
    tcp_site: l_gripper_tool_frame
    hand_body: l_gripper_palm_link
    grasp_weld: l_grasp
    gripper:
      joints: [l_gripper_l_finger_joint, l_gripper_r_finger_joint]
      actuators: [l_gripper]
      bodies: [l_gripper_l_finger_link, l_gripper_r_finger_link]
      open: 0.045
      closed: 0.0
    park: [0.0, 1.25, 0.0, -2.25, 0.0, -1.4, 0.0]
    max_velocity: 0.8
    max_acceleration: 1.5
  - name: right
    side: -1
    joints: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint,
             r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
    actuators: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint,
                r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
    tcp_site: r_gripper_tool_frame
    hand_body: r_gripper_palm_link
    grasp_weld: r_grasp
    gripper:
      joints: [r_gripper_l_finger_joint, r_gripper_r_finger_joint]
      actuators: [r_gripper]
      bodies: [r_gripper_l_finger_link, r_gripper_r_finger_link]
      open: 0.045
      closed: 0.0
    park: [0.0, 1.25, 0.0, -2.25, 0.0, -1.4, 0.0]
    max_velocity: 0.8
    max_acceleration: 1.5
