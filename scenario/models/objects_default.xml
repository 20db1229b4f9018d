<!-- Objects of the default kitchen scene: one instance of each Table 1.1b type at a usual place.
     Generated from scenario/knowledge/objects.yaml by the scene builder (tablesetter objects-xml);
     do not edit by hand. Object frame: bottom centre; collision boxes in geom group 3,
     visuals (in a child body <name>_visual) in group 2. -->
<mujoco>
  <default>
    <default class="object">
      <geom group="3" contype="4" conaffinity="63" friction="1 0.005 0.0001" rgba="0.5 0.5 0.5 1" />
    </default>
    <default class="object_visual">
      <geom group="2" contype="0" conaffinity="0" mass="0" />
    </default>
  </default>
  <worldbody>
    <body name="cup_0" pos="-2.2 2.2 0.47" quat="0.988771 0 0 0.149438">
      <freejoint name="cup_0_joint" />
      <inertial pos="0.0105 0 0.045" mass="0.25" diaginertia="0.000270833 0.000341271 0.000274604" />
      <geom name="cup_0_collision_0" class="object" type="box" pos="0 0 0.045" size="0.035 0.035 0.045" rgba="0.2 0.42 0.8 1" />
      <geom name="cup_0_collision_1" class="object" type="box" pos="0.046 0 0.05" size="0.01 0.005 0.024" rgba="0.2 0.42 0.8 1" />
      <body name="cup_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.045" size="0.037 0.045" rgba="0.2 0.42 0.8 1" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.0905" size="0.032 0.001" rgba="0.12 0.2 0.35 1" />
        <geom class="object_visual" type="capsule" fromto="0.037 0 0.075 0.053 0 0.065" size="0.006" rgba="0.2 0.42 0.8 1" />
        <geom class="object_visual" type="capsule" fromto="0.053 0 0.065 0.053 0 0.035" size="0.006" rgba="0.2 0.42 0.8 1" />
        <geom class="object_visual" type="capsule" fromto="0.053 0 0.035 0.037 0 0.025" size="0.006" rgba="0.2 0.42 0.8 1" />
      </body>
    </body>
    <body name="plate_0" pos="-2.1 2.18 0.12" quat="1 0 0 0">
      <freejoint name="plate_0_joint" />
      <inertial pos="0 0 0.0125" mass="0.4" diaginertia="0.00194083 0.00194083 0.00384" />
      <geom name="plate_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.11 0.11 0.005" rgba="0.96 0.96 0.94 1" />
      <geom name="plate_0_collision_1" class="object" type="box" pos="0.114 0 0.0175" size="0.006 0.12 0.0075" rgba="0.96 0.96 0.94 1" />
      <geom name="plate_0_collision_2" class="object" type="box" pos="-0.114 0 0.0175" size="0.006 0.12 0.0075" rgba="0.96 0.96 0.94 1" />
      <geom name="plate_0_collision_3" class="object" type="box" pos="0 0.114 0.0175" size="0.108 0.006 0.0075" rgba="0.96 0.96 0.94 1" />
      <geom name="plate_0_collision_4" class="object" type="box" pos="0 -0.114 0.0175" size="0.108 0.006 0.0075" rgba="0.96 0.96 0.94 1" />
      <body name="plate_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.0125" size="0.12 0.0125" rgba="0.96 0.96 0.94 1" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.0252" size="0.085 0.0003" rgba="0.84 0.84 0.82 1" />
      </body>
    </body>
    <body name="bowl_0" pos="-0.3 -0.6 0.92" quat="0.995004 0 0 0.0998334">
      <freejoint name="bowl_0_joint" />
      <inertial pos="0 0 0.0325" mass="0.3" diaginertia="0.000595625 0.000595625 0.00098" />
      <geom name="bowl_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.058 0.058 0.005" rgba="0.85 0.35 0.15 1" />
      <geom name="bowl_0_collision_1" class="object" type="box" pos="0.066 0 0.0375" size="0.004 0.07 0.0275" rgba="0.85 0.35 0.15 1" />
      <geom name="bowl_0_collision_2" class="object" type="box" pos="-0.066 0 0.0375" size="0.004 0.07 0.0275" rgba="0.85 0.35 0.15 1" />
      <geom name="bowl_0_collision_3" class="object" type="box" pos="0 0.066 0.0375" size="0.062 0.004 0.0275" rgba="0.85 0.35 0.15 1" />
      <geom name="bowl_0_collision_4" class="object" type="box" pos="0 -0.066 0.0375" size="0.062 0.004 0.0275" rgba="0.85 0.35 0.15 1" />
      <body name="bowl_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.0325" size="0.072 0.0325" rgba="0.85 0.35 0.15 1" />
        <geom class="object_visual" type="cylinder" pos="0 0 0.0651" size="0.064 0.0003" rgba="0.95 0.9 0.8 1" />
      </body>
    </body>
    <body name="spoon_0" pos="-1.62 2.08 0.697" quat="0.707105 0 0 0.707108">
      <freejoint name="spoon_0_joint" />
      <inertial pos="0 0 0.006" mass="0.04" diaginertia="4.33333e-06 8.58133e-05 8.91867e-05" />
      <geom name="spoon_0_collision_0" class="object" type="box" pos="0 0 0.006" size="0.08 0.017 0.006" rgba="0.72 0.73 0.75 1" />
      <body name="spoon_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="ellipsoid" pos="0.05 0 0.006" size="0.03 0.017 0.005" rgba="0.72 0.73 0.75 1" />
        <geom class="object_visual" type="capsule" fromto="-0.078 0 0.006 0.02 0 0.006" size="0.0055" rgba="0.72 0.73 0.75 1" />
      </body>
    </body>
    <body name="butter_knife_0" pos="-1.52 2.1 0.697" quat="0.707105 0 0 0.707108">
      <freejoint name="butter_knife_0_joint" />
      <inertial pos="0 0 0.005" mass="0.05" diaginertia="2.43333e-06 0.000150833 0.000152433" />
      <geom name="butter_knife_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.095 0.011 0.005" rgba="0.72 0.73 0.75 1" />
      <body name="butter_knife_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="box" pos="0.045 0 0.003" size="0.05 0.01 0.0025" rgba="0.72 0.73 0.75 1" />
        <geom class="object_visual" type="box" pos="-0.05 0 0.005" size="0.045 0.008 0.005" rgba="0.3 0.22 0.15 1" />
      </body>
    </body>
    <body name="fish_knife_0" pos="-1.4 2.1 0.697" quat="0.696707 0 0 0.717356">
      <freejoint name="fish_knife_0_joint" />
      <inertial pos="0 0 0.005" mass="0.06" diaginertia="4.42e-06 0.000221 0.00022442" />
      <geom name="fish_knife_0_collision_0" class="object" type="box" pos="0 0 0.005" size="0.105 0.014 0.005" rgba="0.72 0.73 0.75 1" />
      <body name="fish_knife_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="box" pos="0.05 0 0.003" size="0.055 0.0135 0.0025" rgba="0.72 0.73 0.75 1" />
        <geom class="object_visual" type="box" pos="-0.055 0 0.005" size="0.05 0.008 0.005" rgba="0.72 0.73 0.75 1" />
      </body>
    </body>
    <body name="muesli_box_0" pos="-1 -0.6 0.92" quat="0.99875 0 0 0.0499792">
      <freejoint name="muesli_box_0_joint" />
      <inertial pos="0 0 0.14" mass="0.5" diaginertia="0.00344271 0.00477083 0.00168021" />
      <geom name="muesli_box_0_collision_0" class="object" type="box" pos="0 0 0.14" size="0.095 0.0325 0.14" rgba="0.95 0.78 0.15 1" />
      <body name="muesli_box_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="box" pos="0 0 0.14" size="0.095 0.0325 0.14" rgba="0.95 0.78 0.15 1" />
        <geom class="object_visual" type="box" pos="0 0 0.2" size="0.07 0.0327 0.04" rgba="0.8 0.2 0.15 1" />
      </body>
    </body>
    <body name="milk_box_0" pos="-2.7 0.75 0.78" quat="1 0 0 0">
      <freejoint name="milk_box_0_joint" />
      <inertial pos="0 0 0.0975" mass="1.05" diaginertia="0.00375594 0.00375594 0.0008575" />
      <geom name="milk_box_0_collision_0" class="object" type="box" pos="0 0 0.0975" size="0.035 0.035 0.0975" rgba="0.97 0.97 0.97 1" />
      <body name="milk_box_0_visual">
        <inertial pos="0 0 0" mass="1e-05" diaginertia="1e-09 1e-09 1e-09" />
        <geom class="object_visual" type="box" pos="0 0 0.0975" size="0.035 0.035 0.0975" rgba="0.97 0.97 0.97 1" />
        <geom class="object_visual" type="box" pos="0 0 0.06" size="0.0352 0.0352 0.025" rgba="0.2 0.45 0.85 1" />
        <geom class="object_visual" type="capsule" fromto="0 -0.035 0.2 0 0.035 0.2" size="0.006" rgba="0.97 0.97 0.97 1" />
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="world" body2="cup_0_visual" />
    <exclude body1="world" body2="plate_0_visual" />
    <exclude body1="world" body2="bowl_0_visual" />
    <exclude body1="world" body2="spoon_0_visual" />
    <exclude body1="world" body2="butter_knife_0_visual" />
    <exclude body1="world" body2="fish_knife_0_visual" />
    <exclude body1="world" body2="muesli_box_0_visual" />
    <exclude body1="world" body2="milk_box_0_visual" />
  </contact>
</mujoco>
