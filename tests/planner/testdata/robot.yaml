# Robot configuration of the stand-in kitchen (kitchen_robot.xml): which joints, actuators,
# sites and bodies make up the mobile manipulator. Angles in rad, lengths in m.
root_body: base_link
gravity_compensation: true
base:
  joint_x: base_x
  joint_y: base_y
  joint_yaw: base_yaw
  actuator_x: base_x_vel
  actuator_y: base_y_vel
  actuator_yaw: base_yaw_vel
  max_speed: 0.5
  max_acceleration: 0.5
  max_yaw_rate: 0.8
  max_yaw_acceleration: 0.8
  position_gain: 4.0
torso: {joint: torso_lift_joint, actuator: torso_lift_pos}
head:
  pan: {joint: head_pan_joint, actuator: head_pan_pos}
  tilt: {joint: head_tilt_joint, actuator: head_tilt_pos}
  camera: head_camera
arms:
  - name: left
    side: 1
    joints: [l_shoulder_pan_joint, l_shoulder_lift_joint, l_upper_arm_roll_joint, l_elbow_flex_joint,
             l_forearm_roll_joint, l_wrist_flex_joint, l_wrist_roll_joint]
    actuators: [l_shoulder_pan_pos, l_shoulder_lift_pos, l_upper_arm_roll_pos, l_elbow_flex_pos,
                l_forearm_roll_pos, l_wrist_flex_pos, l_wrist_roll_pos]
    tcp_site: l_tcp
    hand_body: l_gripper_palm_link
    grasp_weld: l_grasp_weld
    gripper:
      joints: [l_finger_left_joint, l_finger_right_joint]
      actuators: [l_finger_left_pos, l_finger_right_pos]
      bodies: [l_finger_left_link, l_finger_right_link]
      open: 0.045
      closed: 0.0
    park: [0.3, 1.4, 0.0, -2.3, 0.0, -2.1, 0.0]
    max_velocity: 0.8
    max_acceleration: 1.5
  - name: right
    side: -1
    joints: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint,
             r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
    actuators: [r_shoulder_pan_pos, r_shoulder_lift_pos, r_upper_arm_roll_pos, r_elbow_flex_pos,
                r_forearm_roll_pos, r_wrist_flex_pos, r_wrist_roll_pos]
    tcp_site: r_tcp
    hand_body: r_gripper_palm_link
    grasp_weld: r_grasp_weld
    gripper:
      joints: [r_finger_left_joint, r_finger_right_joint]
      actuators: [r_finger_left_pos, r_finger_right_pos]
      bodies: [r_finger_left_link, r_finger_right_link]
      open: 0.045
      closed: 0.0
    park: [-0.3, 1.4, 0.0, -2.3, 0.0, -2.1, 0.0]
    max_velocity: 0.8
    max_acceleration: 1.5
