<!-- The autoexp kitchen (thesis Figure 1.4): an L-shaped room with a concave free floor; a sink
     counter (top 0.86 m) with a cupboard, three drawers of different depths, a sink and a dishwasher;
     a kitchen island (0.92 m) with two drawers; a fridge with a revolute door; a meal table (0.74 m)
     with two seats and chairs. Names and collision conventions: scenario/models/README.md.
     contype: 1 static furniture, 32 drawers/doors, 4 objects, 2 robot body, 8/16 robot arms.
     Geom groups: 0 furniture, 1 robot, 2 object visuals, 3 object collision shapes.
     Site groups: 3 robot frames, 4 placement regions, seats and handles.
     View it with: mujoco-simulate scenario/models/kitchen.xml -->
<mujoco model="autoexp_kitchen">
  <compiler angle="radian"/>
  <option timestep="0.006" integrator="Euler" cone="pyramidal" iterations="50" tolerance="1e-8"/>
  <size njmax="1000" nconmax="250"/>
  <visual>
    <global offwidth="1280" offheight="960" fovy="45"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
    <map znear="0.02" zfar="30"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.78 0.76 0.72" rgb2="0.68 0.66 0.62" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="12 10" reflectance="0"/>
    <material name="wall_mat" rgba="0.9 0.89 0.86 1"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.9 0.92 0.95" rgb2="0.6 0.65 0.7" width="64" height="64"/>
  </asset>
  <default>
    <default class="furniture">
      <geom type="box" group="0" contype="1" conaffinity="30" friction="1 0.005 0.0001" rgba="0.93 0.93 0.9 1"/>
    </default>
    <default class="articulated">
      <geom type="box" group="0" contype="32" conaffinity="30" friction="1 0.005 0.0001" density="400"/>
      <joint limited="true"/>
    </default>
    <default class="decor">
      <geom type="box" group="0" contype="0" conaffinity="0" mass="0"/>
    </default>
    <default class="articulated_decor">
      <geom type="box" group="0" contype="0" conaffinity="0" density="400"/>
    </default>
    <default class="region">
      <site type="box" group="4" rgba="0.2 0.8 0.2 0.25"/>
    </default>
    <default class="marker">
      <site type="sphere" size="0.01" group="4" rgba="1 0.2 0.2 0.6"/>
    </default>
  </default>

  <include file="robot.xml"/>

  <worldbody>
    <light name="ceiling_light" pos="0 0 3.2" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.48" specular="0.1 0.1 0.1" castshadow="false"/>
    <light name="lamp" pos="0.5 0 2.8" dir="0 0 -1" diffuse="0.35 0.35 0.33" castshadow="true" cutoff="80" exponent="1"/>
    <camera name="overview" pos="2.95 -0.5 3.5" xyaxes="0.174 0.985 0 -0.614 0.109 0.782" fovy="68"/>
    <camera name="top" pos="0 0 7.0" xyaxes="1 0 0 0 1 0" fovy="45"/>
    <camera name="meal_table_view" pos="0.75 -1.7 1.95" xyaxes="0 -1 0 0.696 0 0.719" fovy="55"/>
    <!-- floor and walls (planes facing into the room): room x -3..3, y -2.5..2.5 -->
    <geom name="floor" type="plane" class="furniture" size="3 2.5 0.1" material="floor_mat" rgba="1 1 1 1"/>
    <geom name="wall_north" type="plane" class="furniture" pos="0 2.5 1.1" zaxis="0 -1 0" size="3 1.1 0.1" material="wall_mat"/>
    <geom name="wall_south" type="plane" class="furniture" pos="0 -2.5 1.1" zaxis="0 1 0" size="3 1.1 0.1" material="wall_mat"/>
    <geom name="wall_west" type="plane" class="furniture" pos="-3 0 1.1" zaxis="1 0 0" size="2.5 1.1 0.1" material="wall_mat"/>
    <geom name="wall_east" type="plane" class="furniture" pos="3 0 1.1" zaxis="-1 0 0" size="2.5 1.1 0.1" material="wall_mat"/>
    <!-- pantry block in the south-west corner: x -3..-2, y -2.5..-1.3 (the free floor is concave) -->
    <body name="pantry" childclass="furniture">
      <geom name="pantry_block_0_w" type="box" pos="-2.75 -1.9 0.55" size="0.25 0.6 0.55" rgba="0.9 0.89 0.86 1"/>
      <geom name="pantry_block_0_e" type="box" pos="-2.25 -1.9 0.55" size="0.25 0.6 0.55" rgba="0.9 0.89 0.86 1"/>
      <geom name="pantry_block_1_w" type="box" pos="-2.75 -1.9 1.65" size="0.25 0.6 0.55" rgba="0.9 0.89 0.86 1"/>
      <geom name="pantry_block_1_e" type="box" pos="-2.25 -1.9 1.65" size="0.25 0.6 0.55" rgba="0.9 0.89 0.86 1"/>
    </body>
    <!-- sink counter along the north wall: x -2.4..1.2, front at y=1.9, top 0.86 m; sections of 0.6 m -->
    <body name="cupboard" childclass="furniture">
      <geom name="cupboard_top" type="box" pos="-2.11 2.19 0.84" size="0.31 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="cupboard_plinth" type="box" pos="-2.11 2.23 0.05" size="0.31 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="cupboard_back" type="box" pos="-2.11 2.48 0.46" size="0.31 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="cupboard_side_w" type="box" pos="-2.4 2.18 0.46" size="0.01 0.28 0.36"/>
      <geom name="cupboard_side_e" type="box" pos="-1.8 2.18 0.46" size="0.01 0.28 0.36"/>
      <geom name="cupboard_bottom" type="box" pos="-2.1 2.18 0.11" size="0.29 0.28 0.01"/>
      <geom name="cupboard_shelf" type="box" pos="-2.1 2.195 0.46" size="0.29 0.265 0.01"/>
      <geom name="cupboard_back_panel" type="box" pos="-2.1 2.455 0.47" size="0.29 0.005 0.35"/>
      <site name="cupboard_bottom_shelf" class="region" pos="-2.1 2.185 0.12" size="0.26 0.235 0.002"/>
      <site name="cupboard_top_shelf" class="region" pos="-2.1 2.19 0.47" size="0.26 0.23 0.002"/>
      <site name="sink_counter_left_surface" class="region" pos="-2.1 2.09 0.86" size="0.26 0.15 0.002"/>
      <!-- hinged on the drawer side: the door swings open into the free floor, not towards the fridge -->
      <body name="cupboard_door" pos="-1.805 1.88 0.11" childclass="articulated">
        <joint name="cupboard_door_joint" type="hinge" axis="0 0 1" range="0 2.0" damping="2" frictionloss="0.5" armature="0.2"/>
        <geom name="cupboard_door_panel" type="box" pos="-0.295 0.01 0.35" size="0.295 0.01 0.35" rgba="0.88 0.87 0.82 1"/>
        <geom name="cupboard_door_handle" type="box" pos="-0.42 -0.037 0.54" size="0.008 0.008 0.09" rgba="0.25 0.25 0.27 1"/>
        <geom name="cupboard_door_handle_post_lo" type="box" pos="-0.42 -0.015 0.471" size="0.006 0.015 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="cupboard_door_handle_post_hi" type="box" pos="-0.42 -0.015 0.609" size="0.006 0.015 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="cupboard_door_handle_site" class="marker" pos="-0.42 -0.037 0.54"/>
      </body>
    </body>
    <body name="drawer_column" childclass="furniture">
      <geom name="drawer_column_top" type="box" pos="-1.5 2.19 0.84" size="0.3 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="drawer_column_plinth" type="box" pos="-1.5 2.23 0.05" size="0.3 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="drawer_column_back" type="box" pos="-1.5 2.48 0.46" size="0.3 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="drawer_column_side_w" type="box" pos="-1.8 2.18 0.46" size="0.01 0.28 0.36" class="decor"/>
      <geom name="drawer_column_side_e" type="box" pos="-1.2 2.18 0.46" size="0.01 0.28 0.36" class="decor"/>
      <site name="sink_counter_middle_surface" class="region" pos="-1.5 2.09 0.86" size="0.26 0.15 0.002"/>
      <body name="drawer_sink_top" pos="-1.5 1.9 0.68" childclass="articulated">
        <joint name="drawer_sink_top_joint" type="slide" axis="0 -1 0" range="0 0.340" damping="20" frictionloss="2" armature="1"/>
        <geom name="drawer_sink_top_front" type="box" pos="0 -0.01 0.06" size="0.29 0.01 0.06" rgba="0.88 0.87 0.82 1"/>
        <geom name="drawer_sink_top_bottom" type="box" pos="0 0.21 0.011" size="0.275 0.21 0.006" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_top_side_w" type="box" pos="-0.269 0.21 0.0535" size="0.006 0.21 0.0365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_top_side_e" type="box" pos="0.269 0.21 0.0535" size="0.006 0.21 0.0365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_top_back" type="box" pos="0 0.414 0.0535" size="0.263 0.006 0.0365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_top_handle" type="box" pos="0 -0.045 0.084" size="0.08 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_top_handle_post_w" type="box" pos="-0.07 -0.0325 0.084" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_top_handle_post_e" type="box" pos="0.07 -0.0325 0.084" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="drawer_sink_top_handle_site" class="marker" pos="0 -0.045 0.084"/>
        <site name="drawer_sink_top_interior" class="region" pos="0 0.14 0.017" size="0.245 0.11 0.002"/>
      </body>
      <body name="drawer_sink_middle" pos="-1.5 1.9 0.46" childclass="articulated">
        <joint name="drawer_sink_middle_joint" type="slide" axis="0 -1 0" range="0 0.400" damping="20" frictionloss="2" armature="1"/>
        <geom name="drawer_sink_middle_front" type="box" pos="0 -0.01 0.1" size="0.29 0.01 0.1" rgba="0.88 0.87 0.82 1"/>
        <geom name="drawer_sink_middle_bottom" type="box" pos="0 0.24 0.011" size="0.275 0.24 0.006" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_middle_side_w" type="box" pos="-0.269 0.24 0.0935" size="0.006 0.24 0.0765" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_middle_side_e" type="box" pos="0.269 0.24 0.0935" size="0.006 0.24 0.0765" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_middle_back" type="box" pos="0 0.474 0.0935" size="0.263 0.006 0.0765" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_middle_handle" type="box" pos="0 -0.045 0.14" size="0.08 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_middle_handle_post_w" type="box" pos="-0.07 -0.0325 0.14" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_middle_handle_post_e" type="box" pos="0.07 -0.0325 0.14" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="drawer_sink_middle_handle_site" class="marker" pos="0 -0.045 0.14"/>
        <site name="drawer_sink_middle_interior" class="region" pos="0 0.14 0.017" size="0.245 0.11 0.002"/>
      </body>
      <body name="drawer_sink_bottom" pos="-1.5 1.9 0.12" childclass="articulated">
        <joint name="drawer_sink_bottom_joint" type="slide" axis="0 -1 0" range="0 0.460" damping="20" frictionloss="2" armature="1"/>
        <geom name="drawer_sink_bottom_front" type="box" pos="0 -0.01 0.16" size="0.29 0.01 0.16" rgba="0.88 0.87 0.82 1"/>
        <geom name="drawer_sink_bottom_bottom" type="box" pos="0 0.27 0.011" size="0.275 0.27 0.006" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_bottom_side_w" type="box" pos="-0.269 0.27 0.1535" size="0.006 0.27 0.1365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_bottom_side_e" type="box" pos="0.269 0.27 0.1535" size="0.006 0.27 0.1365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_bottom_back" type="box" pos="0 0.534 0.1535" size="0.263 0.006 0.1365" rgba="0.72 0.56 0.38 1"/>
        <geom name="drawer_sink_bottom_handle" type="box" pos="0 -0.045 0.25" size="0.08 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_bottom_handle_post_w" type="box" pos="-0.07 -0.0325 0.25" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="drawer_sink_bottom_handle_post_e" type="box" pos="0.07 -0.0325 0.25" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="drawer_sink_bottom_handle_site" class="marker" pos="0 -0.045 0.25"/>
        <site name="drawer_sink_bottom_interior" class="region" pos="0 0.14 0.017" size="0.245 0.11 0.002"/>
      </body>
    </body>
    <body name="sink" childclass="furniture">
      <geom name="sink_top" type="box" pos="-0.9 2.19 0.84" size="0.3 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="sink_plinth" type="box" pos="-0.9 2.23 0.05" size="0.3 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="sink_back" type="box" pos="-0.9 2.48 0.46" size="0.3 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="sink_cabinet_front" type="box" pos="-0.9 1.89 0.46" size="0.29 0.01 0.36" rgba="0.88 0.87 0.82 1"/>
      <geom name="sink_basin" type="box" pos="-0.9 2.17 0.8615" size="0.2 0.19 0.0015" class="decor" rgba="0.78 0.79 0.8 1"/>
      <geom name="sink_drain" type="box" pos="-0.9 2.17 0.8635" size="0.02 0.02 0.0005" class="decor" rgba="0.25 0.25 0.27 1"/>
      <geom name="sink_faucet" class="decor" type="capsule" fromto="-0.9 2.42 0.86 -0.9 2.42 1.1" size="0.015" rgba="0.78 0.79 0.8 1"/>
      <geom name="sink_spout" class="decor" type="capsule" fromto="-0.9 2.42 1.1 -0.9 2.3 1.1" size="0.012" rgba="0.78 0.79 0.8 1"/>
      <geom name="sink_knob" type="box" pos="-0.65 1.865 0.7" size="0.01 0.015 0.05" class="decor" rgba="0.25 0.25 0.27 1"/>
    </body>
    <body name="dishwasher" childclass="furniture">
      <geom name="dishwasher_top" type="box" pos="-0.3 2.19 0.84" size="0.3 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="dishwasher_plinth" type="box" pos="-0.3 2.23 0.05" size="0.3 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="dishwasher_back" type="box" pos="-0.3 2.48 0.46" size="0.3 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="dishwasher_side_w" type="box" pos="-0.6 2.18 0.46" size="0.01 0.28 0.36" rgba="0.78 0.79 0.8 1"/>
      <geom name="dishwasher_side_e" type="box" pos="0 2.18 0.46" size="0.01 0.28 0.36" rgba="0.78 0.79 0.8 1"/>
      <geom name="dishwasher_bottom" type="box" pos="-0.3 2.18 0.11" size="0.29 0.28 0.01" rgba="0.78 0.79 0.8 1"/>
      <geom name="dishwasher_back_panel" type="box" pos="-0.3 2.455 0.47" size="0.29 0.005 0.35" rgba="0.78 0.79 0.8 1"/>
      <geom name="dishwasher_rack" type="box" pos="-0.3 2.18 0.395" size="0.27 0.25 0.005" rgba="0.6 0.62 0.66 1"/>
      <site name="dishwasher_rack_surface" class="region" pos="-0.3 2.18 0.4" size="0.25 0.22 0.002"/>
      <body name="dishwasher_door" pos="-0.3 1.89 0.11" childclass="articulated">
        <joint name="dishwasher_door_joint" type="hinge" axis="1 0 0" range="0 1.5708" damping="3" frictionloss="12" armature="0.3" stiffness="4" springref="0"/>
        <geom name="dishwasher_door_panel" type="box" pos="0 0 0.35" size="0.29 0.01 0.35" rgba="0.78 0.79 0.8 1"/>
        <geom name="dishwasher_door_handle" type="box" pos="0 -0.04 0.663" size="0.15 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="dishwasher_door_handle_post_w" type="box" pos="-0.14 -0.0225 0.663" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="dishwasher_door_handle_post_e" type="box" pos="0.14 -0.0225 0.663" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="dishwasher_door_handle_site" class="marker" pos="0 -0.04 0.663"/>
      </body>
    </body>
    <body name="cabinet_0" childclass="furniture">
      <geom name="cabinet_0_top" type="box" pos="0.3 2.19 0.84" size="0.3 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="cabinet_0_plinth" type="box" pos="0.3 2.23 0.05" size="0.3 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="cabinet_0_back" type="box" pos="0.3 2.48 0.46" size="0.3 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="cabinet_0_front" type="box" pos="0.3 1.89 0.46" size="0.29 0.01 0.36" rgba="0.88 0.87 0.82 1"/>
      <geom name="cabinet_0_knob" type="box" pos="0.5 1.865 0.7" size="0.01 0.015 0.05" class="decor" rgba="0.25 0.25 0.27 1"/>
    </body>
    <body name="cabinet_1" childclass="furniture">
      <geom name="cabinet_1_top" type="box" pos="0.91 2.19 0.84" size="0.31 0.31 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="cabinet_1_plinth" type="box" pos="0.91 2.23 0.05" size="0.31 0.27 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="cabinet_1_back" type="box" pos="0.91 2.48 0.46" size="0.31 0.02 0.36" class="decor" rgba="0.93 0.93 0.9 1"/>
      <geom name="cabinet_1_front" type="box" pos="0.9 1.89 0.46" size="0.29 0.01 0.36" rgba="0.88 0.87 0.82 1"/>
      <geom name="cabinet_1_side_e" type="box" pos="1.2 2.2 0.41" size="0.01 0.3 0.41" rgba="0.93 0.93 0.9 1"/>
      <geom name="cabinet_1_knob" type="box" pos="0.7 1.865 0.7" size="0.01 0.015 0.05" class="decor" rgba="0.25 0.25 0.27 1"/>
    </body>
    <body name="sink_area" childclass="furniture">
      <site name="sink_area_surface" class="region" pos="0.6 2.09 0.86" size="0.56 0.15 0.002"/>
    </body>
    <!-- fridge on the west wall: x -3.0..-2.35, y 0.4..1.1, 1.75 m tall, door hinged at its south edge -->
    <body name="fridge" childclass="furniture">
      <geom name="fridge_back_0" type="box" pos="-2.975 0.75 0.45" size="0.025 0.35 0.45" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_side_s_0" type="box" pos="-2.655 0.425 0.45" size="0.295 0.025 0.45" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_side_n_0" type="box" pos="-2.655 1.075 0.45" size="0.295 0.025 0.45" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_back_1" type="box" pos="-2.975 0.75 1.325" size="0.025 0.35 0.425" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_side_s_1" type="box" pos="-2.655 0.425 1.325" size="0.295 0.025 0.425" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_side_n_1" type="box" pos="-2.655 1.075 1.325" size="0.295 0.025 0.425" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_base" type="box" pos="-2.655 0.75 0.19" size="0.295 0.3 0.19" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_ceiling" type="box" pos="-2.655 0.75 1.725" size="0.295 0.3 0.025" rgba="0.95 0.95 0.96 1"/>
      <geom name="fridge_floor" type="box" pos="-2.655 0.75 0.39" size="0.295 0.3 0.01" rgba="0.85 0.9 0.95 1"/>
      <geom name="fridge_shelf_1" type="box" pos="-2.665 0.75 0.77" size="0.285 0.3 0.01" rgba="0.8 0.88 0.95 1"/>
      <geom name="fridge_shelf_2" type="box" pos="-2.665 0.75 1.13" size="0.285 0.3 0.01" rgba="0.8 0.88 0.95 1"/>
      <site name="fridge_bottom_shelf" class="region" pos="-2.57 0.75 0.4" size="0.15 0.25 0.002"/>
      <site name="fridge_middle_shelf" class="region" pos="-2.57 0.75 0.78" size="0.15 0.25 0.002"/>
      <site name="fridge_top_shelf" class="region" pos="-2.57 0.75 1.14" size="0.15 0.25 0.002"/>
      <body name="fridge_door" pos="-2.355 0.405 0.02" childclass="articulated">
        <joint name="fridge_door_joint" type="hinge" axis="0 0 -1" range="0 2.0" damping="3" frictionloss="1" armature="0.5"/>
        <geom name="fridge_door_panel_0" type="box" pos="0.0225 0.345 0.43" size="0.0225 0.345 0.43" rgba="0.95 0.95 0.96 1"/>
        <geom name="fridge_door_panel_1" type="box" pos="0.0225 0.345 1.29" size="0.0225 0.345 0.43" rgba="0.95 0.95 0.96 1"/>
        <geom name="fridge_door_handle" type="box" pos="0.083 0.628 1.05" size="0.008 0.008 0.2" rgba="0.25 0.25 0.27 1"/>
        <geom name="fridge_door_handle_post_lo" type="box" pos="0.0625 0.628 0.876" size="0.0175 0.006 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="fridge_door_handle_post_hi" type="box" pos="0.0625 0.628 1.224" size="0.0175 0.006 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="fridge_door_handle_site" class="marker" pos="0.083 0.628 1.05"/>
      </body>
    </body>
    <!-- kitchen island: x -1.5..0.1, y -1.2..-0.4, top 0.92 m, two drawers facing north -->
    <body name="island_0" childclass="furniture">
      <geom name="island_0_top_s" type="box" pos="-1.11 -1.01 0.9" size="0.41 0.21 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="island_0_top_n" type="box" pos="-1.11 -0.59 0.9" size="0.41 0.21 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="island_0_base" type="box" pos="-1.1 -1.095 0.44" size="0.39 0.105 0.44" rgba="0.72 0.56 0.38 1"/>
      <geom name="island_0_plinth" type="box" pos="-1.1 -0.805 0.05" size="0.39 0.345 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="island_0_lower_front" type="box" pos="-1.1 -0.41 0.39" size="0.39 0.01 0.29" rgba="0.88 0.87 0.82 1"/>
      <geom name="island_0_panel" type="box" pos="-1.49 -0.695 0.49" size="0.01 0.295 0.39" class="decor" rgba="0.72 0.56 0.38 1"/>
      <site name="island_left_surface" class="region" pos="-1.1 -0.59 0.92" size="0.36 0.15 0.002"/>
      <body name="island_drawer_left" pos="-1.1 -0.4 0.7" childclass="articulated">
        <joint name="island_drawer_left_joint" type="slide" axis="0 1 0" range="0 0.450" damping="20" frictionloss="2" armature="1"/>
        <geom name="island_drawer_left_front" type="box" pos="0 0.01 0.08" size="0.39 0.01 0.08" rgba="0.88 0.87 0.82 1"/>
        <geom name="island_drawer_left_bottom" type="box" pos="0 -0.275 0.011" size="0.375 0.275 0.006" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_left_side_w" type="box" pos="-0.369 -0.275 0.0735" size="0.006 0.275 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_left_side_e" type="box" pos="0.369 -0.275 0.0735" size="0.006 0.275 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_left_back" type="box" pos="0 -0.544 0.0735" size="0.363 0.006 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_left_handle" type="box" pos="0 0.045 0.112" size="0.08 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="island_drawer_left_handle_post_w" type="box" pos="-0.07 0.0325 0.112" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="island_drawer_left_handle_post_e" type="box" pos="0.07 0.0325 0.112" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="island_drawer_left_handle_site" class="marker" pos="0 0.045 0.112"/>
        <site name="island_drawer_left_interior" class="region" pos="0 -0.14 0.017" size="0.345 0.11 0.002"/>
      </body>
    </body>
    <body name="island_1" childclass="furniture">
      <geom name="island_1_top_s" type="box" pos="-0.29 -1.01 0.9" size="0.41 0.21 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="island_1_top_n" type="box" pos="-0.29 -0.59 0.9" size="0.41 0.21 0.02" rgba="0.35 0.33 0.32 1"/>
      <geom name="island_1_base" type="box" pos="-0.3 -1.095 0.44" size="0.39 0.105 0.44" rgba="0.72 0.56 0.38 1"/>
      <geom name="island_1_plinth" type="box" pos="-0.3 -0.805 0.05" size="0.39 0.345 0.05" class="decor" rgba="0.55 0.56 0.58 1"/>
      <geom name="island_1_lower_front" type="box" pos="-0.3 -0.41 0.39" size="0.39 0.01 0.29" rgba="0.88 0.87 0.82 1"/>
      <geom name="island_1_panel" type="box" pos="0.09 -0.695 0.49" size="0.01 0.295 0.39" class="decor" rgba="0.72 0.56 0.38 1"/>
      <site name="island_right_surface" class="region" pos="-0.3 -0.59 0.92" size="0.36 0.15 0.002"/>
      <body name="island_drawer_right" pos="-0.3 -0.4 0.7" childclass="articulated">
        <joint name="island_drawer_right_joint" type="slide" axis="0 1 0" range="0 0.450" damping="20" frictionloss="2" armature="1"/>
        <geom name="island_drawer_right_front" type="box" pos="0 0.01 0.08" size="0.39 0.01 0.08" rgba="0.88 0.87 0.82 1"/>
        <geom name="island_drawer_right_bottom" type="box" pos="0 -0.275 0.011" size="0.375 0.275 0.006" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_right_side_w" type="box" pos="-0.369 -0.275 0.0735" size="0.006 0.275 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_right_side_e" type="box" pos="0.369 -0.275 0.0735" size="0.006 0.275 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_right_back" type="box" pos="0 -0.544 0.0735" size="0.363 0.006 0.0565" rgba="0.72 0.56 0.38 1"/>
        <geom name="island_drawer_right_handle" type="box" pos="0 0.045 0.112" size="0.08 0.008 0.008" rgba="0.25 0.25 0.27 1"/>
        <geom name="island_drawer_right_handle_post_w" type="box" pos="-0.07 0.0325 0.112" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <geom name="island_drawer_right_handle_post_e" type="box" pos="0.07 0.0325 0.112" size="0.006 0.0125 0.006" class="articulated_decor" rgba="0.25 0.25 0.27 1"/>
        <site name="island_drawer_right_handle_site" class="marker" pos="0 0.045 0.112"/>
        <site name="island_drawer_right_interior" class="region" pos="0 -0.14 0.017" size="0.345 0.11 0.002"/>
      </body>
    </body>
    <!-- meal table: x 1.3..2.7, y -2.1..-1.3, top 0.74 m; two seats on its north side (persons face south) -->
    <body name="meal_table" childclass="furniture">
      <geom name="meal_table_top_w" type="box" pos="1.65 -1.7 0.725" size="0.35 0.4 0.015" rgba="0.72 0.56 0.38 1"/>
      <geom name="meal_table_top_e" type="box" pos="2.35 -1.7 0.725" size="0.35 0.4 0.015" rgba="0.72 0.56 0.38 1"/>
      <geom name="meal_table_leg_0" type="box" pos="1.36 -2.04 0.355" size="0.03 0.03 0.355" rgba="0.72 0.56 0.38 1"/>
      <geom name="meal_table_leg_1" type="box" pos="2.64 -2.04 0.355" size="0.03 0.03 0.355" rgba="0.72 0.56 0.38 1"/>
      <geom name="meal_table_leg_2" type="box" pos="1.36 -1.36 0.355" size="0.03 0.03 0.355" rgba="0.72 0.56 0.38 1"/>
      <geom name="meal_table_leg_3" type="box" pos="2.64 -1.36 0.355" size="0.03 0.03 0.355" rgba="0.72 0.56 0.38 1"/>
      <site name="meal_table_surface" class="region" pos="2 -1.7 0.74" size="0.65 0.35 0.002"/>
      <site name="meal_table_seat_0" class="region" pos="1.65 -1.52 0.74" size="0.3 0.2 0.002" xyaxes="0 -1 0 1 0 0" rgba="0.9 0.6 0.1 0.25"/>
      <site name="meal_table_seat_1" class="region" pos="2.35 -1.52 0.74" size="0.3 0.2 0.002" xyaxes="0 -1 0 1 0 0" rgba="0.9 0.6 0.1 0.25"/>
    </body>
    <body name="island_seats" childclass="furniture">
      <!-- seats on the island's south side (persons face north) -->
      <site name="island_seat_0" class="region" pos="-1.1 -0.98 0.92" size="0.3 0.2 0.002" xyaxes="0 1 0 -1 0 0" rgba="0.9 0.6 0.1 0.25"/>
      <site name="island_seat_1" class="region" pos="-0.3 -0.98 0.92" size="0.3 0.2 0.002" xyaxes="0 1 0 -1 0 0" rgba="0.9 0.6 0.1 0.25"/>
    </body>
    <body name="chair_0" pos="1.65 -1.12 0" childclass="furniture">
      <geom name="chair_0_seat" type="box" pos="0 0 0.445" size="0.21 0.21 0.015" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_0_leg_0" type="box" pos="-0.18 -0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_0_leg_1" type="box" pos="0.18 -0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_0_leg_2" type="box" pos="-0.18 0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_0_leg_3" type="box" pos="0.18 0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_0_back" type="box" pos="0 0.195 0.69" size="0.21 0.015 0.23" rgba="0.45 0.3 0.18 1"/>
    </body>
    <body name="chair_1" pos="2.35 -1.12 0" childclass="furniture">
      <geom name="chair_1_seat" type="box" pos="0 0 0.445" size="0.21 0.21 0.015" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_1_leg_0" type="box" pos="-0.18 -0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_1_leg_1" type="box" pos="0.18 -0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_1_leg_2" type="box" pos="-0.18 0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_1_leg_3" type="box" pos="0.18 0.18 0.215" size="0.02 0.02 0.215" rgba="0.45 0.3 0.18 1"/>
      <geom name="chair_1_back" type="box" pos="0 0.195 0.69" size="0.21 0.015 0.23" rgba="0.45 0.3 0.18 1"/>
    </body>
  </worldbody>

  <contact>
    <!-- furniture bodies never touch each other: skip them in the broad phase -->
    <exclude body1="world" body2="pantry"/>
    <exclude body1="world" body2="cupboard"/>
    <exclude body1="world" body2="cupboard_door"/>
    <exclude body1="world" body2="drawer_column"/>
    <exclude body1="world" body2="drawer_sink_top"/>
    <exclude body1="world" body2="drawer_sink_middle"/>
    <exclude body1="world" body2="drawer_sink_bottom"/>
    <exclude body1="world" body2="sink"/>
    <exclude body1="world" body2="dishwasher"/>
    <exclude body1="world" body2="dishwasher_door"/>
    <exclude body1="world" body2="cabinet_0"/>
    <exclude body1="world" body2="cabinet_1"/>
    <exclude body1="world" body2="sink_area"/>
    <exclude body1="world" body2="fridge"/>
    <exclude body1="world" body2="fridge_door"/>
    <exclude body1="world" body2="island_0"/>
    <exclude body1="world" body2="island_drawer_left"/>
    <exclude body1="world" body2="island_1"/>
    <exclude body1="world" body2="island_drawer_right"/>
    <exclude body1="world" body2="meal_table"/>
    <exclude body1="world" body2="island_seats"/>
    <exclude body1="world" body2="chair_0"/>
    <exclude body1="world" body2="chair_1"/>
    <exclude body1="pantry" body2="cupboard"/>
    <exclude body1="pantry" body2="cupboard_door"/>
    <exclude body1="pantry" body2="drawer_column"/>
    <exclude body1="pantry" body2="drawer_sink_top"/>
    <exclude body1="pantry" body2="drawer_sink_middle"/>
    <exclude body1="pantry" body2="drawer_sink_bottom"/>
    <exclude body1="pantry" body2="sink"/>
    <exclude body1="pantry" body2="dishwasher"/>
    <exclude body1="pantry" body2="dishwasher_door"/>
    <exclude body1="pantry" body2="cabinet_0"/>
    <exclude body1="pantry" body2="cabinet_1"/>
    <exclude body1="pantry" body2="sink_area"/>
    <exclude body1="pantry" body2="fridge"/>
    <exclude body1="pantry" body2="fridge_door"/>
    <exclude body1="pantry" body2="island_0"/>
    <exclude body1="pantry" body2="island_drawer_left"/>
    <exclude body1="pantry" body2="island_1"/>
    <exclude body1="pantry" body2="island_drawer_right"/>
    <exclude body1="pantry" body2="meal_table"/>
    <exclude body1="pantry" body2="island_seats"/>
    <exclude body1="pantry" body2="chair_0"/>
    <exclude body1="pantry" body2="chair_1"/>
    <exclude body1="cupboard" body2="cupboard_door"/>
    <exclude body1="cupboard" body2="drawer_column"/>
    <exclude body1="cupboard" body2="drawer_sink_top"/>
    <exclude body1="cupboard" body2="drawer_sink_middle"/>
    <exclude body1="cupboard" body2="drawer_sink_bottom"/>
    <exclude body1="cupboard" body2="sink"/>
    <exclude body1="cupboard" body2="dishwasher"/>
    <exclude body1="cupboard" body2="dishwasher_door"/>
    <exclude body1="cupboard" body2="cabinet_0"/>
    <exclude body1="cupboard" body2="cabinet_1"/>
    <exclude body1="cupboard" body2="sink_area"/>
    <exclude body1="cupboard" body2="fridge"/>
    <exclude body1="cupboard" body2="fridge_door"/>
    <exclude body1="cupboard" body2="island_0"/>
    <exclude body1="cupboard" body2="island_drawer_left"/>
    <exclude body1="cupboard" body2="island_1"/>
    <exclude body1="cupboard" body2="island_drawer_right"/>
    <exclude body1="cupboard" body2="meal_table"/>
    <exclude body1="cupboard" body2="island_seats"/>
    <exclude body1="cupboard" body2="chair_0"/>
    <exclude body1="cupboard" body2="chair_1"/>
    <exclude body1="cupboard_door" body2="drawer_column"/>
    <exclude body1="cupboard_door" body2="drawer_sink_top"/>
    <exclude body1="cupboard_door" body2="drawer_sink_middle"/>
    <exclude body1="cupboard_door" body2="drawer_sink_bottom"/>
    <exclude body1="cupboard_door" body2="sink"/>
    <exclude body1="cupboard_door" body2="dishwasher"/>
    <exclude body1="cupboard_door" body2="dishwasher_door"/>
    <exclude body1="cupboard_door" body2="cabinet_0"/>
    <exclude body1="cupboard_door" body2="cabinet_1"/>
    <exclude body1="cupboard_door" body2="sink_area"/>
    <exclude body1="cupboard_door" body2="fridge"/>
    <exclude body1="cupboard_door" body2="fridge_door"/>
    <exclude body1="cupboard_door" body2="island_0"/>
    <exclude body1="cupboard_door" body2="island_drawer_left"/>
    <exclude body1="cupboard_door" body2="island_1"/>
    <exclude body1="cupboard_door" body2="island_drawer_right"/>
    <exclude body1="cupboard_door" body2="meal_table"/>
    <exclude body1="cupboard_door" body2="island_seats"/>
    <exclude body1="cupboard_door" body2="chair_0"/>
    <exclude body1="cupboard_door" body2="chair_1"/>
    <exclude body1="drawer_column" body2="drawer_sink_top"/>
    <exclude body1="drawer_column" body2="drawer_sink_middle"/>
    <exclude body1="drawer_column" body2="drawer_sink_bottom"/>
    <exclude body1="drawer_column" body2="sink"/>
    <exclude body1="drawer_column" body2="dishwasher"/>
    <exclude body1="drawer_column" body2="dishwasher_door"/>
    <exclude body1="drawer_column" body2="cabinet_0"/>
    <exclude body1="drawer_column" body2="cabinet_1"/>
    <exclude body1="drawer_column" body2="sink_area"/>
    <exclude body1="drawer_column" body2="fridge"/>
    <exclude body1="drawer_column" body2="fridge_door"/>
    <exclude body1="drawer_column" body2="island_0"/>
    <exclude body1="drawer_column" body2="island_drawer_left"/>
    <exclude body1="drawer_column" body2="island_1"/>
    <exclude body1="drawer_column" body2="island_drawer_right"/>
    <exclude body1="drawer_column" body2="meal_table"/>
    <exclude body1="drawer_column" body2="island_seats"/>
    <exclude body1="drawer_column" body2="chair_0"/>
    <exclude body1="drawer_column" body2="chair_1"/>
    <exclude body1="drawer_sink_top" body2="drawer_sink_middle"/>
    <exclude body1="drawer_sink_top" body2="drawer_sink_bottom"/>
    <exclude body1="drawer_sink_top" body2="sink"/>
    <exclude body1="drawer_sink_top" body2="dishwasher"/>
    <exclude body1="drawer_sink_top" body2="dishwasher_door"/>
    <exclude body1="drawer_sink_top" body2="cabinet_0"/>
    <exclude body1="drawer_sink_top" body2="cabinet_1"/>
    <exclude body1="drawer_sink_top" body2="sink_area"/>
    <exclude body1="drawer_sink_top" body2="fridge"/>
    <exclude body1="drawer_sink_top" body2="fridge_door"/>
    <exclude body1="drawer_sink_top" body2="island_0"/>
    <exclude body1="drawer_sink_top" body2="island_drawer_left"/>
    <exclude body1="drawer_sink_top" body2="island_1"/>
    <exclude body1="drawer_sink_top" body2="island_drawer_right"/>
    <exclude body1="drawer_sink_top" body2="meal_table"/>
    <exclude body1="drawer_sink_top" body2="island_seats"/>
    <exclude body1="drawer_sink_top" body2="chair_0"/>
    <exclude body1="drawer_sink_top" body2="chair_1"/>
    <exclude body1="drawer_sink_middle" body2="drawer_sink_bottom"/>
    <exclude body1="drawer_sink_middle" body2="sink"/>
    <exclude body1="drawer_sink_middle" body2="dishwasher"/>
    <exclude body1="drawer_sink_middle" body2="dishwasher_door"/>
    <exclude body1="drawer_sink_middle" body2="cabinet_0"/>
    <exclude body1="drawer_sink_middle" body2="cabinet_1"/>
    <exclude body1="drawer_sink_middle" body2="sink_area"/>
    <exclude body1="drawer_sink_middle" body2="fridge"/>
    <exclude body1="drawer_sink_middle" body2="fridge_door"/>
    <exclude body1="drawer_sink_middle" body2="island_0"/>
    <exclude body1="drawer_sink_middle" body2="island_drawer_left"/>
    <exclude body1="drawer_sink_middle" body2="island_1"/>
    <exclude body1="drawer_sink_middle" body2="island_drawer_right"/>
    <exclude body1="drawer_sink_middle" body2="meal_table"/>
    <exclude body1="drawer_sink_middle" body2="island_seats"/>
    <exclude body1="drawer_sink_middle" body2="chair_0"/>
    <exclude body1="drawer_sink_middle" body2="chair_1"/>
    <exclude body1="drawer_sink_bottom" body2="sink"/>
    <exclude body1="drawer_sink_bottom" body2="dishwasher"/>
    <exclude body1="drawer_sink_bottom" body2="dishwasher_door"/>
    <exclude body1="drawer_sink_bottom" body2="cabinet_0"/>
    <exclude body1="drawer_sink_bottom" body2="cabinet_1"/>
    <exclude body1="drawer_sink_bottom" body2="sink_area"/>
    <exclude body1="drawer_sink_bottom" body2="fridge"/>
    <exclude body1="drawer_sink_bottom" body2="fridge_door"/>
    <exclude body1="drawer_sink_bottom" body2="island_0"/>
    <exclude body1="drawer_sink_bottom" body2="island_drawer_left"/>
    <exclude body1="drawer_sink_bottom" body2="island_1"/>
    <exclude body1="drawer_sink_bottom" body2="island_drawer_right"/>
    <exclude body1="drawer_sink_bottom" body2="meal_table"/>
    <exclude body1="drawer_sink_bottom" body2="island_seats"/>
    <exclude body1="drawer_sink_bottom" body2="chair_0"/>
    <exclude body1="drawer_sink_bottom" body2="chair_1"/>
    <exclude body1="sink" body2="dishwasher"/>
    <exclude body1="sink" body2="dishwasher_door"/>
    <exclude body1="sink" body2="cabinet_0"/>
    <exclude body1="sink" body2="cabinet_1"/>
    <exclude body1="sink" body2="sink_area"/>
    <exclude body1="sink" body2="fridge"/>
    <exclude body1="sink" body2="fridge_door"/>
    <exclude body1="sink" body2="island_0"/>
    <exclude body1="sink" body2="island_drawer_left"/>
    <exclude body1="sink" body2="island_1"/>
    <exclude body1="sink" body2="island_drawer_right"/>
    <exclude body1="sink" body2="meal_table"/>
    <exclude body1="sink" body2="island_seats"/>
    <exclude body1="sink" body2="chair_0"/>
    <exclude body1="sink" body2="chair_1"/>
    <exclude body1="dishwasher" body2="dishwasher_door"/>
    <exclude body1="dishwasher" body2="cabinet_0"/>
    <exclude body1="dishwasher" body2="cabinet_1"/>
    <exclude body1="dishwasher" body2="sink_area"/>
    <exclude body1="dishwasher" body2="fridge"/>
    <exclude body1="dishwasher" body2="fridge_door"/>
    <exclude body1="dishwasher" body2="island_0"/>
    <exclude body1="dishwasher" body2="island_drawer_left"/>
    <exclude body1="dishwasher" body2="island_1"/>
    <exclude body1="dishwasher" body2="island_drawer_right"/>
    <exclude body1="dishwasher" body2="meal_table"/>
    <exclude body1="dishwasher" body2="island_seats"/>
    <exclude body1="dishwasher" body2="chair_0"/>
    <exclude body1="dishwasher" body2="chair_1"/>
    <exclude body1="dishwasher_door" body2="cabinet_0"/>
    <exclude body1="dishwasher_door" body2="cabinet_1"/>
    <exclude body1="dishwasher_door" body2="sink_area"/>
    <exclude body1="dishwasher_door" body2="fridge"/>
    <exclude body1="dishwasher_door" body2="fridge_door"/>
    <exclude body1="dishwasher_door" body2="island_0"/>
    <exclude body1="dishwasher_door" body2="island_drawer_left"/>
    <exclude body1="dishwasher_door" body2="island_1"/>
    <exclude body1="dishwasher_door" body2="island_drawer_right"/>
    <exclude body1="dishwasher_door" body2="meal_table"/>
    <exclude body1="dishwasher_door" body2="island_seats"/>
    <exclude body1="dishwasher_door" body2="chair_0"/>
    <exclude body1="dishwasher_door" body2="chair_1"/>
    <exclude body1="cabinet_0" body2="cabinet_1"/>
    <exclude body1="cabinet_0" body2="sink_area"/>
    <exclude body1="cabinet_0" body2="fridge"/>
    <exclude body1="cabinet_0" body2="fridge_door"/>
    <exclude body1="cabinet_0" body2="island_0"/>
    <exclude body1="cabinet_0" body2="island_drawer_left"/>
    <exclude body1="cabinet_0" body2="island_1"/>
    <exclude body1="cabinet_0" body2="island_drawer_right"/>
    <exclude body1="cabinet_0" body2="meal_table"/>
    <exclude body1="cabinet_0" body2="island_seats"/>
    <exclude body1="cabinet_0" body2="chair_0"/>
    <exclude body1="cabinet_0" body2="chair_1"/>
    <exclude body1="cabinet_1" body2="sink_area"/>
    <exclude body1="cabinet_1" body2="fridge"/>
    <exclude body1="cabinet_1" body2="fridge_door"/>
    <exclude body1="cabinet_1" body2="island_0"/>
    <exclude body1="cabinet_1" body2="island_drawer_left"/>
    <exclude body1="cabinet_1" body2="island_1"/>
    <exclude body1="cabinet_1" body2="island_drawer_right"/>
    <exclude body1="cabinet_1" body2="meal_table"/>
    <exclude body1="cabinet_1" body2="island_seats"/>
    <exclude body1="cabinet_1" body2="chair_0"/>
    <exclude body1="cabinet_1" body2="chair_1"/>
    <exclude body1="sink_area" body2="fridge"/>
    <exclude body1="sink_area" body2="fridge_door"/>
    <exclude body1="sink_area" body2="island_0"/>
    <exclude body1="sink_area" body2="island_drawer_left"/>
    <exclude body1="sink_area" body2="island_1"/>
    <exclude body1="sink_area" body2="island_drawer_right"/>
    <exclude body1="sink_area" body2="meal_table"/>
    <exclude body1="sink_area" body2="island_seats"/>
    <exclude body1="sink_area" body2="chair_0"/>
    <exclude body1="sink_area" body2="chair_1"/>
    <exclude body1="fridge" body2="fridge_door"/>
    <exclude body1="fridge" body2="island_0"/>
    <exclude body1="fridge" body2="island_drawer_left"/>
    <exclude body1="fridge" body2="island_1"/>
    <exclude body1="fridge" body2="island_drawer_right"/>
    <exclude body1="fridge" body2="meal_table"/>
    <exclude body1="fridge" body2="island_seats"/>
    <exclude body1="fridge" body2="chair_0"/>
    <exclude body1="fridge" body2="chair_1"/>
    <exclude body1="fridge_door" body2="island_0"/>
    <exclude body1="fridge_door" body2="island_drawer_left"/>
    <exclude body1="fridge_door" body2="island_1"/>
    <exclude body1="fridge_door" body2="island_drawer_right"/>
    <exclude body1="fridge_door" body2="meal_table"/>
    <exclude body1="fridge_door" body2="island_seats"/>
    <exclude body1="fridge_door" body2="chair_0"/>
    <exclude body1="fridge_door" body2="chair_1"/>
    <exclude body1="island_0" body2="island_drawer_left"/>
    <exclude body1="island_0" body2="island_1"/>
    <exclude body1="island_0" body2="island_drawer_right"/>
    <exclude body1="island_0" body2="meal_table"/>
    <exclude body1="island_0" body2="island_seats"/>
    <exclude body1="island_0" body2="chair_0"/>
    <exclude body1="island_0" body2="chair_1"/>
    <exclude body1="island_drawer_left" body2="island_1"/>
    <exclude body1="island_drawer_left" body2="island_drawer_right"/>
    <exclude body1="island_drawer_left" body2="meal_table"/>
    <exclude body1="island_drawer_left" body2="island_seats"/>
    <exclude body1="island_drawer_left" body2="chair_0"/>
    <exclude body1="island_drawer_left" body2="chair_1"/>
    <exclude body1="island_1" body2="island_drawer_right"/>
    <exclude body1="island_1" body2="meal_table"/>
    <exclude body1="island_1" body2="island_seats"/>
    <exclude body1="island_1" body2="chair_0"/>
    <exclude body1="island_1" body2="chair_1"/>
    <exclude body1="island_drawer_right" body2="meal_table"/>
    <exclude body1="island_drawer_right" body2="island_seats"/>
    <exclude body1="island_drawer_right" body2="chair_0"/>
    <exclude body1="island_drawer_right" body2="chair_1"/>
    <exclude body1="meal_table" body2="island_seats"/>
    <exclude body1="meal_table" body2="chair_0"/>
    <exclude body1="meal_table" body2="chair_1"/>
    <exclude body1="island_seats" body2="chair_0"/>
    <exclude body1="island_seats" body2="chair_1"/>
    <exclude body1="chair_0" body2="chair_1"/>
  </contact>

  <!-- tableware and food (generated from scenario/knowledge by the scene builder) -->
  <include file="objects_default.xml"/>
</mujoco>
