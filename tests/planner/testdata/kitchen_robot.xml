<!-- Small stand-in kitchen for planner/ and scenario/process tests: an L-shaped room (a
     pantry block fills the north-east corner), a counter with a cup, a meal table, a drawer
     cabinet (prismatic drawer) and a fridge (revolute door), and a mobile manipulator with
     an omni base (slide x/y + hinge yaw), torso lift, pan/tilt head and two 7-DOF arms with
     parallel grippers. Names follow tests/planner/testdata/robot.yaml. Units: metres, kg. -->
<mujoco model="autoexp_test_kitchen">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="5"/>
  <size njmax="600" nconmax="200"/>

  <visual>
    <global offwidth="800" offheight="600"/>
    <quality shadowsize="0"/>
  </visual>

  <default>
    <geom solref="0.005 1" friction="1 0.01 0.001"/>
    <default class="furniture">
      <geom type="box" rgba="0.72 0.62 0.5 1"/>
    </default>
    <default class="wall">
      <geom type="box" rgba="0.85 0.85 0.8 1"/>
    </default>
    <default class="link">
      <geom rgba="0.75 0.75 0.78 1" density="300"/>
      <joint damping="8" armature="0.05"/>
    </default>
    <default class="finger">
      <geom type="box" rgba="0.2 0.2 0.22 1" friction="1.5 0.02 0.002" density="500"/>
      <joint type="slide" damping="2" armature="0.01"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.55 0.52" rgb2="0.6 0.6 0.57"
             width="300" height="300"/>
    <material name="floor" texture="grid" texrepeat="6 6"/>
  </asset>

  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" diffuse="0.8 0.8 0.8" castshadow="false"/>
    <light pos="-2 -2 4" dir="0.4 0.4 -1" diffuse="0.4 0.4 0.4" castshadow="false"/>
    <camera name="overview" pos="0.5 -6.5 6.5" xyaxes="1 0 0 0 0.7 0.7"/>
    <geom name="floor" type="plane" size="3.2 3.2 0.1" material="floor"/>

    <!-- Room: outer walls, and the pantry block that makes the free space L-shaped. -->
    <geom name="wall_south" class="wall" pos="0 -3.05 0.5" size="3.1 0.05 0.5"/>
    <geom name="wall_north" class="wall" pos="0 3.05 0.5" size="3.1 0.05 0.5"/>
    <geom name="wall_west" class="wall" pos="-3.05 0 0.5" size="0.05 3.1 0.5"/>
    <geom name="wall_east" class="wall" pos="3.05 0 0.5" size="0.05 3.1 0.5"/>
    <geom name="pantry_block" class="wall" pos="1.9 1.9 0.5" size="1.1 1.1 0.5" rgba="0.8 0.78 0.7 1"/>

    <!-- Counter along the south wall (top at 0.9 m). -->
    <body name="counter" pos="0 -2.7 0">
      <geom name="counter_body" class="furniture" pos="0 0 0.45" size="0.9 0.3 0.45"/>
    </body>

    <!-- Meal table in the north-west (top at 0.75 m). -->
    <body name="meal_table" pos="-2.0 1.5 0">
      <geom name="meal_table_top" class="furniture" pos="0 0 0.73" size="0.5 0.7 0.02"/>
      <geom name="meal_table_leg1" class="furniture" pos="0.45 0.65 0.355" size="0.03 0.03 0.355"/>
      <geom name="meal_table_leg2" class="furniture" pos="-0.45 0.65 0.355" size="0.03 0.03 0.355"/>
      <geom name="meal_table_leg3" class="furniture" pos="0.45 -0.65 0.355" size="0.03 0.03 0.355"/>
      <geom name="meal_table_leg4" class="furniture" pos="-0.45 -0.65 0.355" size="0.03 0.03 0.355"/>
    </body>

    <!-- Drawer cabinet against the south wall, opening towards +y; the drawer slides 0..0.4 m. -->
    <body name="cabinet" pos="1.9 -2.7 0">
      <geom name="cabinet_left" class="furniture" pos="-0.4 0 0.4" size="0.02 0.3 0.4"/>
      <geom name="cabinet_right" class="furniture" pos="0.4 0 0.4" size="0.02 0.3 0.4"/>
      <geom name="cabinet_top" class="furniture" pos="0 0 0.79" size="0.42 0.3 0.01"/>
      <geom name="cabinet_bottom" class="furniture" pos="0 0 0.25" size="0.38 0.3 0.25"/>
      <geom name="cabinet_back" class="furniture" pos="0 -0.28 0.64" size="0.38 0.02 0.14"/>
      <body name="drawer" pos="0 0.02 0.6">
        <joint name="drawer_joint" type="slide" axis="0 1 0" range="0 0.4" damping="5"/>
        <geom name="drawer_bottom" class="furniture" pos="0 0 -0.07" size="0.36 0.27 0.01" rgba="0.65 0.55 0.45 1"/>
        <geom name="drawer_front" class="furniture" pos="0 0.28 0.04" size="0.38 0.015 0.12" rgba="0.65 0.55 0.45 1"/>
        <geom name="drawer_back" class="furniture" pos="0 -0.26 0" size="0.36 0.01 0.07" rgba="0.65 0.55 0.45 1"/>
        <geom name="drawer_side_l" class="furniture" pos="-0.35 0 0" size="0.01 0.27 0.07" rgba="0.65 0.55 0.45 1"/>
        <geom name="drawer_side_r" class="furniture" pos="0.35 0 0" size="0.01 0.27 0.07" rgba="0.65 0.55 0.45 1"/>
        <geom name="drawer_handle" type="box" pos="0 0.325 0.06" size="0.09 0.012 0.012" rgba="0.3 0.3 0.3 1"/>
        <geom name="drawer_handle_post_l" type="box" pos="-0.08 0.305 0.06" size="0.01 0.01 0.01" rgba="0.3 0.3 0.3 1"/>
        <geom name="drawer_handle_post_r" type="box" pos="0.08 0.305 0.06" size="0.01 0.01 0.01" rgba="0.3 0.3 0.3 1"/>
      </body>
    </body>

    <!-- Fridge against the west wall, door facing +x, hinged at its south edge. -->
    <body name="fridge" pos="-2.65 -1.6 0">
      <geom name="fridge_body" class="furniture" pos="0 0 0.8" size="0.35 0.4 0.8" rgba="0.92 0.92 0.95 1"/>
      <body name="fridge_door" pos="0.37 -0.4 0">
        <joint name="fridge_door_joint" type="hinge" axis="0 0 1" range="0 1.75" damping="3"/>
        <geom name="fridge_door_panel" type="box" pos="0 0.4 0.8" size="0.02 0.4 0.78" rgba="0.88 0.88 0.92 1"/>
        <geom name="fridge_handle" type="box" pos="0.065 0.72 1.0" size="0.012 0.012 0.12" rgba="0.3 0.3 0.3 1"/>
        <geom name="fridge_handle_post_t" type="box" pos="0.037 0.72 1.1" size="0.017 0.01 0.01" rgba="0.3 0.3 0.3 1"/>
        <geom name="fridge_handle_post_b" type="box" pos="0.037 0.72 0.9" size="0.017 0.01 0.01" rgba="0.3 0.3 0.3 1"/>
      </body>
    </body>

    <!-- Objects. -->
    <body name="cup" pos="0.0 -2.55 0.951">
      <freejoint name="cup_joint"/>
      <geom name="cup_geom" type="box" size="0.035 0.035 0.05" mass="0.3" rgba="0.15 0.35 0.8 1"/>
    </body>
    <body name="plate" pos="0.5 -2.6 0.91">
      <freejoint name="plate_joint"/>
      <geom name="plate_geom" type="box" size="0.1 0.1 0.01" mass="0.4" rgba="0.95 0.95 0.9 1"/>
    </body>

    <!-- The robot. -->
    <body name="base_link" pos="0 0 0">
      <joint name="base_x" type="slide" axis="1 0 0" damping="20"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="20"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="10"/>
      <geom name="base_geom" type="box" pos="0 0 0.18" size="0.31 0.31 0.15" mass="60" rgba="0.3 0.32 0.35 1"/>
      <body name="torso_link" pos="-0.05 0 0.35">
        <joint name="torso_lift_joint" type="slide" axis="0 0 1" range="0 0.3" damping="200" armature="1"/>
        <geom name="torso_geom" type="box" pos="-0.05 0 0.28" size="0.12 0.15 0.28" mass="15" rgba="0.4 0.42 0.45 1"/>
        <body name="head_pan_link" pos="-0.02 0 0.66">
          <joint name="head_pan_joint" type="hinge" axis="0 0 1" range="-2.5 2.5" damping="1" armature="0.01"/>
          <geom name="head_neck" type="cylinder" size="0.03 0.05" mass="0.5" rgba="0.3 0.3 0.3 1"/>
          <body name="head_tilt_link" pos="0 0 0.08">
            <joint name="head_tilt_joint" type="hinge" axis="0 1 0" range="-0.5 1.2" damping="1" armature="0.01"/>
            <geom name="head_geom" type="box" size="0.06 0.12 0.05" mass="1" rgba="0.25 0.25 0.3 1"/>
            <camera name="head_camera" pos="0.07 0 0" xyaxes="0 -1 0 0 0 1" fovy="58"/>
          </body>
        </body>

        <!-- Left arm. -->
        <body name="l_shoulder_pan_link" pos="0.05 0.19 0.45" childclass="link">
          <joint name="l_shoulder_pan_joint" axis="0 0 1" range="-0.7 2.3"/>
          <geom name="l_shoulder_geom" type="cylinder" size="0.075 0.1" mass="3"/>
          <body name="l_shoulder_lift_link" pos="0.1 0 0">
            <joint name="l_shoulder_lift_joint" axis="0 1 0" range="-0.5 1.4"/>
            <geom name="l_shoulder_lift_geom" type="sphere" size="0.065" mass="1.5"/>
            <body name="l_upper_arm_roll_link">
              <joint name="l_upper_arm_roll_joint" axis="1 0 0" range="-0.8 3.9"/>
              <geom name="l_upper_arm_geom" type="capsule" fromto="0.06 0 0 0.34 0 0" size="0.05" mass="2"/>
              <body name="l_elbow_flex_link" pos="0.4 0 0">
                <joint name="l_elbow_flex_joint" axis="0 1 0" range="-2.3 0"/>
                <geom name="l_elbow_geom" type="sphere" size="0.05" mass="0.5"/>
                <body name="l_forearm_roll_link">
                  <joint name="l_forearm_roll_joint" axis="1 0 0" range="-3.14 3.14"/>
                  <geom name="l_forearm_geom" type="capsule" fromto="0.06 0 0 0.27 0 0" size="0.042" mass="1.2"/>
                  <body name="l_wrist_flex_link" pos="0.321 0 0">
                    <joint name="l_wrist_flex_joint" axis="0 1 0" range="-2.1 0"/>
                    <geom name="l_wrist_geom" type="sphere" size="0.035" mass="0.3"/>
                    <body name="l_gripper_palm_link">
                      <joint name="l_wrist_roll_joint" axis="1 0 0" range="-3.14 3.14"/>
                      <geom name="l_palm_geom" type="box" pos="0.06 0 0" size="0.03 0.05 0.025" mass="0.4" rgba="0.3 0.3 0.32 1"/>
                      <site name="l_tcp" pos="0.135 0 0" size="0.005" rgba="1 0 0 1"/>
                      <body name="l_finger_left_link" pos="0.135 0 0" childclass="finger">
                        <joint name="l_finger_left_joint" axis="0 1 0" range="0 0.05"/>
                        <geom name="l_finger_left_geom" pos="0 0.008 0" size="0.045 0.008 0.014"/>
                      </body>
                      <body name="l_finger_right_link" pos="0.135 0 0" childclass="finger">
                        <joint name="l_finger_right_joint" axis="0 -1 0" range="0 0.05"/>
                        <geom name="l_finger_right_geom" pos="0 -0.008 0" size="0.045 0.008 0.014"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>

        <!-- Right arm (mirror of the left one). -->
        <body name="r_shoulder_pan_link" pos="0.05 -0.19 0.45" childclass="link">
          <joint name="r_shoulder_pan_joint" axis="0 0 1" range="-2.3 0.7"/>
          <geom name="r_shoulder_geom" type="cylinder" size="0.075 0.1" mass="3"/>
          <body name="r_shoulder_lift_link" pos="0.1 0 0">
            <joint name="r_shoulder_lift_joint" axis="0 1 0" range="-0.5 1.4"/>
            <geom name="r_shoulder_lift_geom" type="sphere" size="0.065" mass="1.5"/>
            <body name="r_upper_arm_roll_link">
              <joint name="r_upper_arm_roll_joint" axis="1 0 0" range="-3.9 0.8"/>
              <geom name="r_upper_arm_geom" type="capsule" fromto="0.06 0 0 0.34 0 0" size="0.05" mass="2"/>
              <body name="r_elbow_flex_link" pos="0.4 0 0">
                <joint name="r_elbow_flex_joint" axis="0 1 0" range="-2.3 0"/>
                <geom name="r_elbow_geom" type="sphere" size="0.05" mass="0.5"/>
                <body name="r_forearm_roll_link">
                  <joint name="r_forearm_roll_joint" axis="1 0 0" range="-3.14 3.14"/>
                  <geom name="r_forearm_geom" type="capsule" fromto="0.06 0 0 0.27 0 0" size="0.042" mass="1.2"/>
                  <body name="r_wrist_flex_link" pos="0.321 0 0">
                    <joint name="r_wrist_flex_joint" axis="0 1 0" range="-2.1 0"/>
                    <geom name="r_wrist_geom" type="sphere" size="0.035" mass="0.3"/>
                    <body name="r_gripper_palm_link">
                      <joint name="r_wrist_roll_joint" axis="1 0 0" range="-3.14 3.14"/>
                      <geom name="r_palm_geom" type="box" pos="0.06 0 0" size="0.03 0.05 0.025" mass="0.4" rgba="0.3 0.3 0.32 1"/>
                      <site name="r_tcp" pos="0.135 0 0" size="0.005" rgba="1 0 0 1"/>
                      <body name="r_finger_left_link" pos="0.135 0 0" childclass="finger">
                        <joint name="r_finger_left_joint" axis="0 1 0" range="0 0.05"/>
                        <geom name="r_finger_left_geom" pos="0 0.008 0" size="0.045 0.008 0.014"/>
                      </body>
                      <body name="r_finger_right_link" pos="0.135 0 0" childclass="finger">
                        <joint name="r_finger_right_joint" axis="0 -1 0" range="0 0.05"/>
                        <geom name="r_finger_right_geom" pos="0 -0.008 0" size="0.045 0.008 0.014"/>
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

  <contact>
    <exclude body1="l_upper_arm_roll_link" body2="l_forearm_roll_link"/>
    <exclude body1="l_forearm_roll_link" body2="l_gripper_palm_link"/>
    <exclude body1="l_finger_left_link" body2="l_finger_right_link"/>
    <exclude body1="l_shoulder_pan_link" body2="l_upper_arm_roll_link"/>
    <exclude body1="r_upper_arm_roll_link" body2="r_forearm_roll_link"/>
    <exclude body1="r_forearm_roll_link" body2="r_gripper_palm_link"/>
    <exclude body1="r_finger_left_link" body2="r_finger_right_link"/>
    <exclude body1="r_shoulder_pan_link" body2="r_upper_arm_roll_link"/>
    <exclude body1="base_link" body2="l_shoulder_pan_link"/>
    <exclude body1="base_link" body2="r_shoulder_pan_link"/>
    <exclude body1="base_link" body2="head_pan_link"/>
  </contact>

  <equality>
    <!-- Grasp welds, inactive until a grasp engages; body2 is re-pointed at the grasped object. -->
    <weld name="l_grasp_weld" body1="l_gripper_palm_link" body2="cup" active="false" solref="0.004 1"/>
    <weld name="r_grasp_weld" body1="r_gripper_palm_link" body2="cup" active="false" solref="0.004 1"/>
  </equality>

  <actuator>
    <velocity name="base_x_vel" joint="base_x" kv="3000" forcerange="-1500 1500"/>
    <velocity name="base_y_vel" joint="base_y" kv="3000" forcerange="-1500 1500"/>
    <velocity name="base_yaw_vel" joint="base_yaw" kv="800" forcerange="-600 600"/>
    <position name="torso_lift_pos" joint="torso_lift_joint" kp="30000" ctrlrange="0 0.3" forcerange="-3000 3000"/>
    <position name="head_pan_pos" joint="head_pan_joint" kp="30" ctrlrange="-2.5 2.5"/>
    <position name="head_tilt_pos" joint="head_tilt_joint" kp="30" ctrlrange="-0.5 1.2"/>

    <position name="l_shoulder_pan_pos" joint="l_shoulder_pan_joint" kp="1500" ctrlrange="-0.7 2.3"/>
    <position name="l_shoulder_lift_pos" joint="l_shoulder_lift_joint" kp="1500" ctrlrange="-0.5 1.4"/>
    <position name="l_upper_arm_roll_pos" joint="l_upper_arm_roll_joint" kp="800" ctrlrange="-0.8 3.9"/>
    <position name="l_elbow_flex_pos" joint="l_elbow_flex_joint" kp="800" ctrlrange="-2.3 0"/>
    <position name="l_forearm_roll_pos" joint="l_forearm_roll_joint" kp="300" ctrlrange="-3.14 3.14"/>
    <position name="l_wrist_flex_pos" joint="l_wrist_flex_joint" kp="300" ctrlrange="-2.1 0"/>
    <position name="l_wrist_roll_pos" joint="l_wrist_roll_joint" kp="200" ctrlrange="-3.14 3.14"/>
    <position name="l_finger_left_pos" joint="l_finger_left_joint" kp="300" ctrlrange="0 0.05"/>
    <position name="l_finger_right_pos" joint="l_finger_right_joint" kp="300" ctrlrange="0 0.05"/>

    <position name="r_shoulder_pan_pos" joint="r_shoulder_pan_joint" kp="1500" ctrlrange="-2.3 0.7"/>
    <position name="r_shoulder_lift_pos" joint="r_shoulder_lift_joint" kp="1500" ctrlrange="-0.5 1.4"/>
    <position name="r_upper_arm_roll_pos" joint="r_upper_arm_roll_joint" kp="800" ctrlrange="-3.9 0.8"/>
    <position name="r_elbow_flex_pos" joint="r_elbow_flex_joint" kp="800" ctrlrange="-2.3 0"/>
    <position name="r_forearm_roll_pos" joint="r_forearm_roll_joint" kp="300" ctrlrange="-3.14 3.14"/>
    <position name="r_wrist_flex_pos" joint="r_wrist_flex_joint" kp="300" ctrlrange="-2.1 0"/>
    <position name="r_wrist_roll_pos" joint="r_wrist_roll_joint" kp="200" ctrlrange="-3.14 3.14"/>
    <position name="r_finger_left_pos" joint="r_finger_left_joint" kp="300" ctrlrange="0 0.05"/>
    <position name="r_finger_right_pos" joint="r_finger_right_joint" kp="300" ctrlrange="0 0.05"/>
  </actuator>
</mujoco>
