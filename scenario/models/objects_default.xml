<!-- Default objects of the kitchen (one instance of each Table 1.1b type at a usual place),
     written by the scene builder from scenario/knowledge/objects.yaml. Object body frame: bottom
     centre; collision boxes in geom group 3, visuals in group 2. -->
<mujoco>
  <default>
    <default class="object">
      <geom group="3" contype="4" conaffinity="63" friction="1 0.005 0.0001" rgba="0.5 0.5 0.5 1"/>
    </default>
    <default class="object_visual">
      <geom group="2" contype="0" conaffinity="0" mass="0"/>
    </default>
  </default>
  <worldbody>
    <body name="cup_0" pos="-2.2 2.2 0.47" quat="0.9888 0 0 0.1494">
      <freejoint name="cup_0_joint"/>
      <inertial pos="0.01 0 0.045" mass="0.25" diaginertia="0.0002708 0.0003375 0.0002708"/>
      <geom name="cup_0_collision_0" class="object" type="box" pos="0 0 0.045" size="0.035 0.035 0.045"/>
      <geom name="cup_0_collision_1" class="object" type="box" pos="0.045 0 0.05" size="0.01 0.005 0.025"/>
      <body name="cup_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.045" size="0.037 0.045" rgba="0.2 0.42 0.8 1"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.0905" size="0.032 0.001" rgba="0.12 0.2 0.35 1"/>
        <geom class="object_visual" type="capsule" fromto="0.037 0 0.075 0.052 0 0.06" size="0.006" rgba="0.2 0.42 0.8 1"/>
        <geom class="object_visual" type="capsule" fromto="0.052 0 0.06 0.052 0 0.035" size="0.006" rgba="0.2 0.42 0.8 1"/>
        <geom class="object_visual" type="capsule" fromto="0.052 0 0.035 0.037 0 0.025" size="0.006" rgba="0.2 0.42 0.8 1"/>
      </body>
    </body>
    <body name="plate_0" pos="-2.1 2.18 0.12" quat="1 0 0 0">
      <freejoint name="plate_0_joint"/>
      <inertial pos="0 0 0.0125" mass="0.4" diaginertia="0.001941 0.001941 0.00384"/>
      <geom name="plate_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.11 0.11 0.005"/>
      <geom name="plate_0_collision_1" class="object" type="box" pos="0.114 0 0.0175" size="0.006 0.12 0.0075"/>
      <geom name="plate_0_collision_2" class="object" type="box" pos="-0.114 0 0.0175" size="0.006 0.12 0.0075"/>
      <geom name="plate_0_collision_3" class="object" type="box" pos="0 0.114 0.0175" size="0.108 0.006 0.0075"/>
      <geom name="plate_0_collision_4" class="object" type="box" pos="0 -0.114 0.0175" size="0.108 0.006 0.0075"/>
      <body name="plate_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.0125" size="0.12 0.0125" rgba="0.96 0.96 0.94 1"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.0252" size="0.085 0.0002" rgba="0.86 0.86 0.84 1"/>
      </body>
    </body>
    <body name="bowl_0" pos="0.3 2.2 0.86" quat="0.995 0 0 0.09983">
      <freejoint name="bowl_0_joint"/>
      <inertial pos="0 0 0.0325" mass="0.3" diaginertia="0.0005956 0.0005956 0.00098"/>
      <geom name="bowl_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.058 0.058 0.005"/>
      <geom name="bowl_0_collision_1" class="object" type="box" pos="0.066 0 0.0375" size="0.004 0.07 0.0275"/>
      <geom name="bowl_0_collision_2" class="object" type="box" pos="-0.066 0 0.0375" size="0.004 0.07 0.0275"/>
      <geom name="bowl_0_collision_3" class="object" type="box" pos="0 0.066 0.0375" size="0.062 0.004 0.0275"/>
      <geom name="bowl_0_collision_4" class="object" type="box" pos="0 -0.066 0.0375" size="0.062 0.004 0.0275"/>
      <body name="bowl_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.0325" size="0.072 0.0325" rgba="0.85 0.35 0.15 1"/>
        <geom class="object_visual" type="cylinder" pos="0 0 0.0651" size="0.064 0.0002" rgba="0.95 0.9 0.8 1"/>
      </body>
    </body>
    <body name="spoon_0" pos="-1.62 2.08 0.697" quat="0.7071 0 0 0.7071">
      <freejoint name="spoon_0_joint"/>
      <inertial pos="0 0 0.006" mass="0.04" diaginertia="4.333e-06 8.581e-05 8.919e-05"/>
      <geom name="spoon_0_collision_0" class="object" type="box" pos="0 0 0.006" size="0.08 0.017 0.006"/>
      <body name="spoon_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="ellipsoid" pos="0.05 0 0.006" size="0.03 0.017 0.005" rgba="0.72 0.73 0.75 1"/>
        <geom class="object_visual" type="capsule" fromto="-0.078 0 0.006 0.02 0 0.006" size="0.0055" rgba="0.72 0.73 0.75 1"/>
      </body>
    </body>
    <body name="butter_knife_0" pos="-1.52 2.1 0.697" quat="0.7071 0 0 0.7071">
      <freejoint name="butter_knife_0_joint"/>
      <inertial pos="0 0 0.005" mass="0.05" diaginertia="2.433e-06 0.0001508 0.0001524"/>
      <geom name="butter_knife_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.095 0.011 0.005"/>
      <body name="butter_knife_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="box" pos="0.045 0 0.003" size="0.05 0.01 0.0025" rgba="0.72 0.73 0.75 1"/>
        <geom class="object_visual" type="box" pos="-0.05 0 0.005" size="0.045 0.008 0.005" rgba="0.3 0.22 0.15 1"/>
      </body>
    </body>
    <body name="fish_knife_0" pos="-1.4 2.1 0.697" quat="0.6967 0 0 0.7174">
      <freejoint name="fish_knife_0_joint"/>
      <inertial pos="0 0 0.005" mass="0.06" diaginertia="4.42e-06 0.000221 0.0002244"/>
      <geom name="fish_knife_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.105 0.014 0.005"/>
      <body name="fish_knife_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="box" pos="0.05 0 0.003" size="0.055 0.0135 0.0025" rgba="0.72 0.73 0.75 1"/>
        <geom class="object_visual" type="box" pos="-0.055 0 0.005" size="0.05 0.008 0.005" rgba="0.72 0.73 0.75 1"/>
      </body>
    </body>
    <body name="muesli_box_0" pos="-0.5 -0.8 0.92" quat="0.9988 0 0 0.04998">
      <freejoint name="muesli_box_0_joint"/>
      <inertial pos="0 0 0.14" mass="0.5" diaginertia="0.003443 0.004771 0.00168"/>
      <geom name="muesli_box_0_collision_0" class="object" type="box" pos="0 0 0.14" size="0.095 0.0325 0.14"/>
      <body name="muesli_box_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="box" pos="0 0 0.14" size="0.095 0.0325 0.14" rgba="0.95 0.78 0.15 1"/>
        <geom class="object_visual" type="box" pos="0 0 0.2" size="0.07 0.0327 0.04" rgba="0.8 0.2 0.15 1"/>
      </body>
    </body>
    <body name="milk_box_0" pos="-2.7 0.75 0.78" quat="1 0 0 0">
      <freejoint name="milk_box_0_joint"/>
      <inertial pos="0 0 0.0975" mass="1.05" diaginertia="0.003756 0.003756 0.0008575"/>
      <geom name="milk_box_0_collision_0" class="object" type="box" pos="0 0 0.0975" size="0.035 0.035 0.0975"/>
      <body name="milk_box_0_visual">
        <inertial pos="0 0 0" mass="1e-4" diaginertia="1e-8 1e-8 1e-8"/>
        <geom class="object_visual" type="box" pos="0 0 0.0975" size="0.035 0.035 0.0975" rgba="0.97 0.97 0.97 1"/>
        <geom class="object_visual" type="box" pos="0 0 0.06" size="0.0352 0.0352 0.025" rgba="0.2 0.45 0.85 1"/>
        <geom class="object_visual" type="capsule" fromto="0 -0.035 0.2 0 0.035 0.2" size="0.006" rgba="0.97 0.97 0.97 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
