<!-- PR2-like two-armed mobile manipulator (thesis Appendix A.1) for the autoexp kitchen.
     Omnidirectional base (world-frame slides x/y + yaw hinge, velocity actuators), prismatic
     torso lift, pan/tilt head with the head camera, two 7-DOF arms with PR2 link offsets and
     joint limits, parallel-jaw grippers opening 0-9 cm (as the PR2's), and one weld equality per arm for
     grasp fixation. Names are listed in scenario/models/README.md and stay stable.
     Collision bits: contype 2 = robot body, 8 = left arm, 16 = right arm (see README).
     All robot geoms are in geom group 1, so mj_ray can exclude the robot. -->
<mujoco model="pr2_like">
  <compiler angle="radian"/>
  <default>
    <default class="robot">
      <joint limited="true" damping="0"/>
      <geom group="1" contype="2" conaffinity="37" rgba="0.75 0.76 0.78 1" friction="1 0.005 0.0001"/>
      <position ctrllimited="true" forcelimited="true"/>
      <default class="robot_visual">
        <geom contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
    <default class="l_arm">
      <joint limited="true"/>
      <geom group="1" contype="8" conaffinity="53" rgba="0.78 0.8 0.84 1"/>
      <default class="l_finger">
        <geom type="box" size="0.03 0.004 0.01" mass="0.05" friction="1.5 0.01 0.0001" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
    <default class="r_arm">
      <joint limited="true"/>
      <geom group="1" contype="16" conaffinity="45" rgba="0.78 0.8 0.84 1"/>
      <default class="r_finger">
        <geom type="box" size="0.03 0.004 0.01" mass="0.05" friction="1.5 0.01 0.0001" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- base_link: qpos of base_x/base_y/base_yaw is the world pose of the base footprint -->
    <body name="base_link" childclass="robot">
      <joint name="base_x_joint" type="slide" axis="1 0 0" limited="false"/>
      <joint name="base_y_joint" type="slide" axis="0 1 0" limited="false"/>
      <joint name="base_yaw_joint" type="hinge" axis="0 0 1" limited="false"/>
      <geom name="base_geom" type="box" pos="0 0 0.19" size="0.33 0.33 0.15" mass="100" rgba="0.25 0.26 0.28 1"/>
      <geom name="base_laser" class="robot_visual" type="box" pos="0.29 0 0.36" size="0.03 0.03 0.02" rgba="0.1 0.1 0.1 1"/>
      <geom name="torso_column_geom" type="box" pos="-0.1 0 0.56" size="0.08 0.12 0.22" mass="10" rgba="0.3 0.3 0.32 1"/>
      <site name="base_footprint" pos="0 0 0" size="0.02" group="3"/>
      <body name="torso_lift_link" pos="-0.05 0 0.79">
        <joint name="torso_lift_joint" type="slide" axis="0 0 1" range="0 0.33" damping="5000" armature="10"/>
        <geom name="torso_lift_geom" type="box" pos="0 0 -0.05" size="0.11 0.14 0.2" mass="20" rgba="0.85 0.86 0.88 1"/>
        <body name="head_pan_link" pos="-0.017 0 0.38">
          <joint name="head_pan_joint" axis="0 0 1" range="-3.007 3.007" damping="3" armature="0.05"/>
          <geom name="head_neck_geom" type="capsule" fromto="0 0 -0.16 0 0 -0.02" size="0.04" mass="1" rgba="0.3 0.3 0.32 1"/>
          <body name="head_tilt_link" pos="0.068 0 0">
            <joint name="head_tilt_joint" axis="0 1 0" range="-0.471 1.396" damping="3" armature="0.05"/>
            <geom name="head_geom" type="box" pos="0 0 0.04" size="0.08 0.14 0.06" mass="1.5" rgba="0.85 0.86 0.88 1"/>
            <geom name="head_sensor_geom" class="robot_visual" type="box" pos="0.04 0 0.125" size="0.03 0.11 0.022" rgba="0.08 0.08 0.08 1"/>
            <!-- head camera (Kinect-like): looks along +x of head_tilt_link, 58 x 45 degrees -->
            <camera name="head_camera" pos="0.075 0 0.125" xyaxes="0 -1 0 0 0 1" fovy="45"/>
            <site name="head_camera_site" pos="0.075 0 0.125" size="0.01" group="3"/>
          </body>
        </body>

      <!-- left arm: 7 DOF, PR2 link offsets and joint limits -->
      <body name="l_shoulder_pan_link" pos="0 0.188 0" childclass="l_arm">
        <joint name="l_shoulder_pan_joint" axis="0 0 1" range="-0.5646 2.1354" damping="80" armature="0.2"/>
        <geom name="l_shoulder_pan_geom" type="capsule" fromto="0 0 -0.11 0 0 0.06" size="0.08" mass="5"/>
        <body name="l_shoulder_lift_link" pos="0.1 0 0">
          <joint name="l_shoulder_lift_joint" axis="0 1 0" range="-0.5236 1.3963" damping="80" armature="0.2"/>
          <geom name="l_shoulder_lift_geom" type="capsule" fromto="0 -0.05 0 0 0.05 0" size="0.065" mass="2"/>
          <body name="l_upper_arm_roll_link">
            <joint name="l_upper_arm_roll_joint" axis="1 0 0" range="-0.8 3.9" damping="40" armature="0.1"/>
            <geom name="l_upper_arm_geom" type="capsule" fromto="0.08 0 0 0.33 0 0" size="0.06" mass="3"/>
            <body name="l_elbow_flex_link" pos="0.4 0 0">
              <joint name="l_elbow_flex_joint" axis="0 1 0" range="-2.3213 0" damping="40" armature="0.1"/>
              <geom name="l_elbow_geom" type="capsule" fromto="0 -0.04 0 0 0.04 0" size="0.055" mass="1"/>
              <body name="l_forearm_roll_link">
                <joint name="l_forearm_roll_joint" axis="1 0 0" range="-3.1416 3.1416" damping="10" armature="0.05"/>
                <geom name="l_forearm_geom" type="capsule" fromto="0.07 0 0 0.26 0 0" size="0.05" mass="1.5"/>
                <body name="l_wrist_flex_link" pos="0.321 0 0">
                  <joint name="l_wrist_flex_joint" axis="0 1 0" range="-2.18 0" damping="10" armature="0.05"/>
                  <geom name="l_wrist_flex_geom" type="capsule" fromto="0 -0.03 0 0 0.03 0" size="0.035" mass="0.5"/>
                  <body name="l_wrist_roll_link">
                    <joint name="l_wrist_roll_joint" axis="1 0 0" range="-3.1416 3.1416" damping="3" armature="0.02"/>
                    <body name="l_gripper_palm_link">
                      <geom name="l_gripper_palm_geom" type="box" pos="0.07 0 0" size="0.05 0.05 0.025" mass="0.6"/>
                      <site name="l_gripper_tool_frame" pos="0.17 0 0" size="0.008" rgba="1 0.5 0 1" group="3"/>
                      <body name="l_gripper_l_finger_link">
                        <joint name="l_gripper_l_finger_joint" type="slide" axis="0 1 0" range="0 0.045" damping="10" armature="0.1"/>
                        <geom name="l_gripper_l_finger_geom" class="l_finger" pos="0.15 0.004 0"/>
                      </body>
                      <body name="l_gripper_r_finger_link">
                        <joint name="l_gripper_r_finger_joint" type="slide" axis="0 -1 0" range="0 0.045" damping="10" armature="0.1"/>
                        <geom name="l_gripper_r_finger_geom" class="l_finger" pos="0.15 -0.004 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right arm: 7 DOF, PR2 link offsets and joint limits -->
      <body name="r_shoulder_pan_link" pos="0 -0.188 0" childclass="r_arm">
        <joint name="r_shoulder_pan_joint" axis="0 0 1" range="-2.1354 0.5646" damping="80" armature="0.2"/>
        <geom name="r_shoulder_pan_geom" type="capsule" fromto="0 0 -0.11 0 0 0.06" size="0.08" mass="5"/>
        <body name="r_shoulder_lift_link" pos="0.1 0 0">
          <joint name="r_shoulder_lift_joint" axis="0 1 0" range="-0.5236 1.3963" damping="80" armature="0.2"/>
          <geom name="r_shoulder_lift_geom" type="capsule" fromto="0 -0.05 0 0 0.05 0" size="0.065" mass="2"/>
          <body name="r_upper_arm_roll_link">
            <joint name="r_upper_arm_roll_joint" axis="1 0 0" range="-3.9 0.8" damping="40" armature="0.1"/>
            <geom name="r_upper_arm_geom" type="capsule" fromto="0.08 0 0 0.33 0 0" size="0.06" mass="3"/>
            <body name="r_elbow_flex_link" pos="0.4 0 0">
              <joint name="r_elbow_flex_joint" axis="0 1 0" range="-2.3213 0" damping="40" armature="0.1"/>
              <geom name="r_elbow_geom" type="capsule" fromto="0 -0.04 0 0 0.04 0" size="0.055" mass="1"/>
              <body name="r_forearm_roll_link">
                <joint name="r_forearm_roll_joint" axis="1 0 0" range="-3.1416 3.1416" damping="10" armature="0.05"/>
                <geom name="r_forearm_geom" type="capsule" fromto="0.07 0 0 0.26 0 0" size="0.05" mass="1.5"/>
                <body name="r_wrist_flex_link" pos="0.321 0 0">
                  <joint name="r_wrist_flex_joint" axis="0 1 0" range="-2.18 0" damping="10" armature="0.05"/>
                  <geom name="r_wrist_flex_geom" type="capsule" fromto="0 -0.03 0 0 0.03 0" size="0.035" mass="0.5"/>
                  <body name="r_wrist_roll_link">
                    <joint name="r_wrist_roll_joint" axis="1 0 0" range="-3.1416 3.1416" damping="3" armature="0.02"/>
                    <body name="r_gripper_palm_link">
                      <geom name="r_gripper_palm_geom" type="box" pos="0.07 0 0" size="0.05 0.05 0.025" mass="0.6"/>
                      <site name="r_gripper_tool_frame" pos="0.17 0 0" size="0.008" rgba="1 0.5 0 1" group="3"/>
                      <body name="r_gripper_l_finger_link">
                        <joint name="r_gripper_l_finger_joint" type="slide" axis="0 1 0" range="0 0.045" damping="10" armature="0.1"/>
                        <geom name="r_gripper_l_finger_geom" class="r_finger" pos="0.15 0.004 0"/>
                      </body>
                      <body name="r_gripper_r_finger_link">
                        <joint name="r_gripper_r_finger_joint" type="slide" axis="0 -1 0" range="0 0.045" damping="10" armature="0.1"/>
                        <geom name="r_gripper_r_finger_geom" class="r_finger" pos="0.15 -0.004 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- gripper fingers move symmetrically -->
    <joint name="l_gripper_coupling" joint1="l_gripper_r_finger_joint" joint2="l_gripper_l_finger_joint" polycoef="0 1 0 0 0"/>
    <joint name="r_gripper_coupling" joint1="r_gripper_r_finger_joint" joint2="r_gripper_l_finger_joint" polycoef="0 1 0 0 0"/>
    <!-- grasp fixation (the thesis's Gazebo attache plugin): inactive at load. To attach, point
         m->eq_obj2id at the object's body, write the current palm->object pose into
         eq_data[3..9] and set m->eq_active = 1 (see README). -->
    <weld name="l_grasp" body1="l_gripper_palm_link" active="false"/>
    <weld name="r_grasp" body1="r_gripper_palm_link" active="false"/>
  </equality>

  <actuator>
    <velocity name="base_x_joint" joint="base_x_joint" kv="8000" ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-1500 1500"/>
    <velocity name="base_y_joint" joint="base_y_joint" kv="8000" ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-1500 1500"/>
    <velocity name="base_yaw_joint" joint="base_yaw_joint" kv="500" ctrllimited="true" ctrlrange="-1.5 1.5" forcelimited="true" forcerange="-300 300"/>
    <position name="torso_lift_joint" joint="torso_lift_joint" kp="100000" ctrllimited="true" ctrlrange="0 0.33" forcelimited="true" forcerange="-3000 3000"/>
    <position name="head_pan_joint" joint="head_pan_joint" kp="30" ctrllimited="true" ctrlrange="-3.007 3.007" forcelimited="true" forcerange="-10 10"/>
    <position name="head_tilt_joint" joint="head_tilt_joint" kp="30" ctrllimited="true" ctrlrange="-0.471 1.396" forcelimited="true" forcerange="-10 10"/>
    <position ctrllimited="true" forcelimited="true" name="l_shoulder_pan_joint" joint="l_shoulder_pan_joint" kp="1500" ctrlrange="-0.5646 2.1354" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="l_shoulder_lift_joint" joint="l_shoulder_lift_joint" kp="1500" ctrlrange="-0.5236 1.3963" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="l_upper_arm_roll_joint" joint="l_upper_arm_roll_joint" kp="800" ctrlrange="-0.8 3.9" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="l_elbow_flex_joint" joint="l_elbow_flex_joint" kp="800" ctrlrange="-2.3213 0" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="l_forearm_roll_joint" joint="l_forearm_roll_joint" kp="300" ctrlrange="-3.1416 3.1416" forcerange="-30 30"/>
    <position ctrllimited="true" forcelimited="true" name="l_wrist_flex_joint" joint="l_wrist_flex_joint" kp="300" ctrlrange="-2.18 0" forcerange="-20 20"/>
    <position ctrllimited="true" forcelimited="true" name="l_wrist_roll_joint" joint="l_wrist_roll_joint" kp="100" ctrlrange="-3.1416 3.1416" forcerange="-20 20"/>
    <position ctrllimited="true" forcelimited="true" name="l_gripper" joint="l_gripper_l_finger_joint" kp="1000" ctrlrange="0 0.045" forcerange="-40 40"/>
    <position ctrllimited="true" forcelimited="true" name="r_shoulder_pan_joint" joint="r_shoulder_pan_joint" kp="1500" ctrlrange="-2.1354 0.5646" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="r_shoulder_lift_joint" joint="r_shoulder_lift_joint" kp="1500" ctrlrange="-0.5236 1.3963" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="r_upper_arm_roll_joint" joint="r_upper_arm_roll_joint" kp="800" ctrlrange="-3.9 0.8" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="r_elbow_flex_joint" joint="r_elbow_flex_joint" kp="800" ctrlrange="-2.3213 0" forcerange="-60 60"/>
    <position ctrllimited="true" forcelimited="true" name="r_forearm_roll_joint" joint="r_forearm_roll_joint" kp="300" ctrlrange="-3.1416 3.1416" forcerange="-30 30"/>
    <position ctrllimited="true" forcelimited="true" name="r_wrist_flex_joint" joint="r_wrist_flex_joint" kp="300" ctrlrange="-2.18 0" forcerange="-20 20"/>
    <position ctrllimited="true" forcelimited="true" name="r_wrist_roll_joint" joint="r_wrist_roll_joint" kp="100" ctrlrange="-3.1416 3.1416" forcerange="-20 20"/>
    <position ctrllimited="true" forcelimited="true" name="r_gripper" joint="r_gripper_l_finger_joint" kp="1000" ctrlrange="0 0.045" forcerange="-40 40"/>
  </actuator>

  <custom>
    <!-- joint velocity limits (rad/s or m/s, PR2 values) for the embodiment's trajectory timing -->
    <numeric name="vmax_l_shoulder_pan_joint" data="2.088"/>
    <numeric name="vmax_l_shoulder_lift_joint" data="2.082"/>
    <numeric name="vmax_l_upper_arm_roll_joint" data="3.27"/>
    <numeric name="vmax_l_elbow_flex_joint" data="3.3"/>
    <numeric name="vmax_l_forearm_roll_joint" data="3.6"/>
    <numeric name="vmax_l_wrist_flex_joint" data="3.078"/>
    <numeric name="vmax_l_wrist_roll_joint" data="3.6"/>
    <numeric name="vmax_l_gripper_l_finger_joint" data="0.04"/>
    <numeric name="vmax_r_shoulder_pan_joint" data="2.088"/>
    <numeric name="vmax_r_shoulder_lift_joint" data="2.082"/>
    <numeric name="vmax_r_upper_arm_roll_joint" data="3.27"/>
    <numeric name="vmax_r_elbow_flex_joint" data="3.3"/>
    <numeric name="vmax_r_forearm_roll_joint" data="3.6"/>
    <numeric name="vmax_r_wrist_flex_joint" data="3.078"/>
    <numeric name="vmax_r_wrist_roll_joint" data="3.6"/>
    <numeric name="vmax_r_gripper_l_finger_joint" data="0.04"/>
    <numeric name="vmax_base_x_joint" data="1.0"/>
    <numeric name="vmax_base_y_joint" data="1.0"/>
    <numeric name="vmax_base_yaw_joint" data="1.5"/>
    <numeric name="vmax_torso_lift_joint" data="0.05"/>
    <numeric name="vmax_head_pan_joint" data="6.0"/>
    <numeric name="vmax_head_tilt_joint" data="5.0"/>
  </custom>
</mujoco>
