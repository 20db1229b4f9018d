#!/usr/bin/env python3
# Authoring aid: writes scenario/models/kitchen.xml (run: python3 scenario/models/tools/generate_kitchen.py scenario/models/kitchen.xml). Coordinates in metres, x east, y north,
# z up; the world origin is free floor where the robot starts.
# Performance rules (MuJoCo 2.2.2 computes body AABBs from geom bounding spheres and runs
# narrow phase on every geom pair whose spheres overlap): small static bodies, no geom larger
# than ~0.7 m, walls and floor as planes, unreachable internals visual only.
import sys

out = []
def w(s=""):
    out.append(s)

def fmt(*v):
    return " ".join(f"{x:.4g}" for x in v)

def box(name, lo, hi, cls=None, rgba=None, extra=""):
    c = [(a + b) / 2 for a, b in zip(lo, hi)]
    h = [(b - a) / 2 for a, b in zip(lo, hi)]
    attrs = f'name="{name}" type="box" pos="{fmt(*c)}" size="{fmt(*h)}"'
    if cls:
        attrs += f' class="{cls}"'
    if rgba:
        attrs += f' rgba="{rgba}"'
    return f"<geom {attrs}{extra}/>"

def region(name, lo, hi, z, extra=""):
    c = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, z]
    h = [(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, 0.002]
    return f'<site name="{name}" class="region" pos="{fmt(*c)}" size="{fmt(*h)}"{extra}/>'

WOOD = "0.72 0.56 0.38 1"
WHITE = "0.93 0.93 0.9 1"
GREY = "0.55 0.56 0.58 1"
TOP = "0.35 0.33 0.32 1"
STEEL = "0.78 0.79 0.8 1"
FRONT = "0.88 0.87 0.82 1"
HANDLE = "0.25 0.25 0.27 1"
FW = "0.95 0.95 0.96 1"

def open_body(name, comment=None):
    if comment:
        w(f"    <!-- {comment} -->")
    w(f'    <body name="{name}" childclass="furniture">')

def close_body():
    w("    </body>")

# ---------------------------------------------------------------- drawers
REACH_BAND = 0.28  # m behind a drawer's front where objects may lie


def drawer(name, x0, x1, yfront, zlo, zhi, depth, travel, s, ind):
    """A drawer whose front spans x0..x1, closed front face at yfront, opening toward s*y."""
    xc = (x0 + x1) / 2
    wx = (x1 - x0) / 2 - 0.01   # half width of the front panel
    bx = wx - 0.015              # half width of the box
    h = zhi - zlo
    L = []
    L.append(f'{ind}<body name="{name}" pos="{fmt(xc, yfront, zlo)}" childclass="articulated">')
    L.append(f'{ind}  <joint name="{name}_joint" type="slide" axis="0 {s} 0" range="0 {travel:.3f}" damping="20" frictionloss="2" armature="1"/>')
    ya, yb = sorted((0.0, -s * depth))
    L.append(f'{ind}  ' + box(f"{name}_front", (-wx, min(0, s * 0.02), 0.0), (wx, max(0, s * 0.02), h), rgba=FRONT))
    L.append(f'{ind}  ' + box(f"{name}_bottom", (-bx, ya, 0.005), (bx, yb, 0.017), rgba=WOOD))
    wall_h = h - 0.03
    L.append(f'{ind}  ' + box(f"{name}_side_w", (-bx, ya, 0.017), (-bx + 0.012, yb, wall_h), rgba=WOOD))
    L.append(f'{ind}  ' + box(f"{name}_side_e", (bx - 0.012, ya, 0.017), (bx, yb, wall_h), rgba=WOOD))
    yback = -s * depth
    L.append(f'{ind}  ' + box(f"{name}_back", (-bx + 0.012, min(yback, yback + s * 0.012), 0.017), (bx - 0.012, max(yback, yback + s * 0.012), wall_h), rgba=WOOD))
    hz = h * 0.7 if h < 0.25 else h - 0.07
    hy = s * 0.045
    L.append(f'{ind}  ' + box(f"{name}_handle", (-0.08, hy - 0.008, hz - 0.008), (0.08, hy + 0.008, hz + 0.008), rgba=HANDLE))
    for sx in (-0.07, 0.07):
        L.append(f'{ind}  ' + box(f"{name}_handle_post_{'w' if sx < 0 else 'e'}", (sx - 0.006, min(s * 0.02, hy), hz - 0.006), (sx + 0.006, max(s * 0.02, hy), hz + 0.006), cls="articulated_decor", rgba=HANDLE))
    L.append(f'{ind}  <site name="{name}_handle_site" class="marker" pos="{fmt(0, hy, hz)}"/>')
    # Things lie in the front REACH_BAND of the drawer (a cutlery insert): from the free floor in
    # front of the pulled-out drawer the arm reaches no deeper.
    band = min(depth, REACH_BAND)
    ia, ib = sorted((-s * 0.03, -s * (band - 0.03)))
    L.append(f'{ind}  ' + region(f"{name}_interior", (-bx + 0.03, ia), (bx - 0.03, ib), 0.017))
    L.append(f"{ind}</body>")
    return L

# ---------------------------------------------------------------- header
w('<!-- The autoexp kitchen (thesis Figure 1.4): an L-shaped room with a concave free floor; a sink')
w('     counter (top 0.86 m) with a cupboard, three drawers of different depths, a sink and a dishwasher;')
w('     a kitchen island (0.92 m) with two drawers; a fridge with a revolute door; a meal table (0.74 m)')
w('     with two seats and chairs. Names and collision conventions: scenario/models/README.md.')
w('     contype: 1 static furniture, 32 drawers/doors, 4 objects, 2 robot body, 8/16 robot arms.')
w('     Geom groups: 0 furniture, 1 robot, 2 object visuals, 3 object collision shapes.')
w('     Site groups: 3 robot frames, 4 placement regions, seats and handles.')
w('     View it with: mujoco-simulate scenario/models/kitchen.xml -->')
w('<mujoco model="autoexp_kitchen">')
w('  <compiler angle="radian"/>')
w('  <option timestep="0.002" integrator="Euler" cone="pyramidal" iterations="50" tolerance="1e-8"/>')
w('  <size njmax="1000" nconmax="250"/>')
w('  <visual>')
w('    <global offwidth="1280" offheight="960" fovy="45"/>')
w('    <quality shadowsize="2048"/>')
w('    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>')
w('    <map znear="0.02" zfar="30"/>')
w('  </visual>')
w('  <asset>')
w('    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.78 0.76 0.72" rgb2="0.68 0.66 0.62" width="256" height="256"/>')
w('    <material name="floor_mat" texture="floor_tex" texrepeat="12 10" reflectance="0"/>')
w('    <material name="wall_mat" rgba="0.9 0.89 0.86 1"/>')
w('    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.9 0.92 0.95" rgb2="0.6 0.65 0.7" width="64" height="64"/>')
w('  </asset>')
w('  <default>')
w('    <default class="furniture">')
w('      <geom type="box" group="0" contype="1" conaffinity="30" friction="1 0.005 0.0001" rgba="' + WHITE + '"/>')
w('    </default>')
w('    <default class="articulated">')
w('      <geom type="box" group="0" contype="32" conaffinity="30" friction="1 0.005 0.0001" density="400"/>')
w('      <joint limited="true"/>')
w('    </default>')
w('    <default class="decor">')
w('      <geom type="box" group="0" contype="0" conaffinity="0" mass="0"/>')
w('    </default>')
w('    <default class="articulated_decor">')
w('      <geom type="box" group="0" contype="0" conaffinity="0" density="400"/>')
w('    </default>')
w('    <default class="region">')
w('      <site type="box" group="4" rgba="0.2 0.8 0.2 0.25"/>')
w('    </default>')
w('    <default class="marker">')
w('      <site type="sphere" size="0.01" group="4" rgba="1 0.2 0.2 0.6"/>')
w('    </default>')
w('  </default>')
w('')
w('  <include file="robot.xml"/>')
w('')
w('  <worldbody>')
w('    <light name="ceiling_light" pos="0 0 3.2" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.48" specular="0.1 0.1 0.1" castshadow="false"/>')
w('    <light name="lamp" pos="0.5 0 2.8" dir="0 0 -1" diffuse="0.35 0.35 0.33" castshadow="true" cutoff="80" exponent="1"/>')
w('    <camera name="overview" pos="2.95 -0.5 3.5" xyaxes="0.174 0.985 0 -0.614 0.109 0.782" fovy="68"/>')
w('    <camera name="top" pos="0 0 7.0" xyaxes="1 0 0 0 1 0" fovy="45"/>')
w('    <camera name="meal_table_view" pos="0.75 -1.7 1.95" xyaxes="0 -1 0 0.696 0 0.719" fovy="55"/>')
w('    <!-- floor and walls (planes facing into the room): room x -3..3, y -2.5..2.5 -->')
w('    <geom name="floor" type="plane" class="furniture" size="3 2.5 0.1" material="floor_mat" rgba="1 1 1 1"/>')
w('    <geom name="wall_north" type="plane" class="furniture" pos="0 2.5 1.1" zaxis="0 -1 0" size="3 1.1 0.1" material="wall_mat"/>')
w('    <geom name="wall_south" type="plane" class="furniture" pos="0 -2.5 1.1" zaxis="0 1 0" size="3 1.1 0.1" material="wall_mat"/>')
w('    <geom name="wall_west" type="plane" class="furniture" pos="-3 0 1.1" zaxis="1 0 0" size="2.5 1.1 0.1" material="wall_mat"/>')
w('    <geom name="wall_east" type="plane" class="furniture" pos="3 0 1.1" zaxis="-1 0 0" size="2.5 1.1 0.1" material="wall_mat"/>')

# pantry block in the south-west corner (makes the free floor L-shaped / concave)
open_body("pantry", "pantry block in the south-west corner: x -3..-2, y -2.5..-1.3 (the free floor is concave)")
for i, (z0, z1) in enumerate(((0, 1.1), (1.1, 2.2))):
    w('      ' + box(f"pantry_block_{i}_w", (-3.0, -2.5, z0), (-2.5, -1.3, z1), rgba="0.9 0.89 0.86 1"))
    w('      ' + box(f"pantry_block_{i}_e", (-2.5, -2.5, z0), (-2.0, -1.3, z1), rgba="0.9 0.89 0.86 1"))
close_body()

# ---------------------------------------------------------------- sink counter
Y0, Y1, ZT = 1.9, 2.5, 0.86
def counter_top(name, x0, x1):
    w('      ' + box(f"{name}_top", (x0, 1.88, ZT - 0.04), (x1, Y1, ZT), rgba=TOP))
    w('      ' + box(f"{name}_plinth", (x0, 1.96, 0), (x1, Y1, 0.1), cls="decor", rgba=GREY))
    w('      ' + box(f"{name}_back", (x0, 2.46, 0.1), (x1, Y1, ZT - 0.04), cls="decor", rgba=WHITE))

w("    <!-- sink counter along the north wall: x -2.4..1.2, front at y=1.9, top 0.86 m; sections of 0.6 m -->")
# cupboard section -2.4..-1.8
open_body("cupboard", None)
counter_top("cupboard", -2.42, -1.8)
w('      ' + box("cupboard_side_w", (-2.41, Y0, 0.1), (-2.39, 2.46, ZT - 0.04)))
w('      ' + box("cupboard_side_e", (-1.81, Y0, 0.1), (-1.79, 2.46, ZT - 0.04)))
w('      ' + box("cupboard_bottom", (-2.39, Y0, 0.1), (-1.81, 2.46, 0.12)))
w('      ' + box("cupboard_shelf", (-2.39, 1.93, 0.45), (-1.81, 2.46, 0.47)))
w('      ' + box("cupboard_back_panel", (-2.39, 2.45, 0.12), (-1.81, 2.46, ZT - 0.04)))
w('      ' + region("cupboard_bottom_shelf", (-2.36, 1.95), (-1.84, 2.42), 0.12))
w('      ' + region("cupboard_top_shelf", (-2.36, 1.96), (-1.84, 2.42), 0.47))
w('      ' + region("sink_counter_left_surface", (-2.36, 1.94), (-1.84, 2.24), ZT))
w('      <body name="cupboard_door" pos="-2.395 1.88 0.11" childclass="articulated">')
w('        <joint name="cupboard_door_joint" type="hinge" axis="0 0 -1" range="0 2.0" damping="2" frictionloss="0.5" armature="0.2"/>')
w('        ' + box("cupboard_door_panel", (0.0, 0.0, 0.0), (0.59, 0.02, 0.70), rgba=FRONT))
w('        ' + box("cupboard_door_handle", (0.52, -0.045, 0.45), (0.536, -0.029, 0.63), rgba=HANDLE))
w('        ' + box("cupboard_door_handle_post_lo", (0.522, -0.03, 0.465), (0.534, 0.0, 0.477), cls="articulated_decor", rgba=HANDLE))
w('        ' + box("cupboard_door_handle_post_hi", (0.522, -0.03, 0.603), (0.534, 0.0, 0.615), cls="articulated_decor", rgba=HANDLE))
w('        <site name="cupboard_door_handle_site" class="marker" pos="0.528 -0.037 0.54"/>')
w('      </body>')
close_body()
# drawer column -1.8..-1.2
open_body("drawer_column", None)
counter_top("drawer_column", -1.8, -1.2)
w('      ' + box("drawer_column_side_w", (-1.81, Y0, 0.1), (-1.79, 2.46, ZT - 0.04), cls="decor"))
w('      ' + box("drawer_column_side_e", (-1.21, Y0, 0.1), (-1.19, 2.46, ZT - 0.04), cls="decor"))
w('      ' + region("sink_counter_middle_surface", (-1.76, 1.94), (-1.24, 2.24), ZT))
for L in drawer("drawer_sink_top", -1.8, -1.2, 1.9, 0.68, 0.80, 0.42, 0.34, -1, "      "):
    w(L)
for L in drawer("drawer_sink_middle", -1.8, -1.2, 1.9, 0.46, 0.66, 0.48, 0.40, -1, "      "):
    w(L)
for L in drawer("drawer_sink_bottom", -1.8, -1.2, 1.9, 0.12, 0.44, 0.54, 0.46, -1, "      "):
    w(L)
close_body()
# sink section -1.2..-0.6
open_body("sink", None)
counter_top("sink", -1.2, -0.6)
w('      ' + box("sink_cabinet_front", (-1.19, Y0 - 0.02, 0.1), (-0.61, Y0, ZT - 0.04), rgba=FRONT))
w('      ' + box("sink_basin", (-1.1, 1.98, ZT), (-0.7, 2.36, ZT + 0.003), cls="decor", rgba=STEEL))
w('      ' + box("sink_drain", (-0.92, 2.15, ZT + 0.003), (-0.88, 2.19, ZT + 0.004), cls="decor", rgba=HANDLE))
w('      <geom name="sink_faucet" class="decor" type="capsule" fromto="-0.9 2.42 0.86 -0.9 2.42 1.1" size="0.015" rgba="' + STEEL + '"/>')
w('      <geom name="sink_spout" class="decor" type="capsule" fromto="-0.9 2.42 1.1 -0.9 2.3 1.1" size="0.012" rgba="' + STEEL + '"/>')
w('      ' + box("sink_knob", (-0.66, Y0 - 0.05, 0.65), (-0.64, Y0 - 0.02, 0.75), cls="decor", rgba=HANDLE))
close_body()
# dishwasher section -0.6..0.0
open_body("dishwasher", None)
counter_top("dishwasher", -0.6, 0.0)
w('      ' + box("dishwasher_side_w", (-0.61, Y0, 0.1), (-0.59, 2.46, ZT - 0.04), rgba=STEEL))
w('      ' + box("dishwasher_side_e", (-0.01, Y0, 0.1), (0.01, 2.46, ZT - 0.04), rgba=STEEL))
w('      ' + box("dishwasher_bottom", (-0.59, Y0, 0.1), (-0.01, 2.46, 0.12), rgba=STEEL))
w('      ' + box("dishwasher_back_panel", (-0.59, 2.45, 0.12), (-0.01, 2.46, ZT - 0.04), rgba=STEEL))
w('      ' + box("dishwasher_rack", (-0.57, 1.93, 0.39), (-0.03, 2.43, 0.40), rgba="0.6 0.62 0.66 1"))
w('      ' + region("dishwasher_rack_surface", (-0.55, 1.96), (-0.05, 2.4), 0.40))
w('      <body name="dishwasher_door" pos="-0.3 1.89 0.11" childclass="articulated">')
w('        <joint name="dishwasher_door_joint" type="hinge" axis="1 0 0" range="0 1.5708" damping="3" frictionloss="12" armature="0.3" stiffness="4" springref="0"/>')
w('        ' + box("dishwasher_door_panel", (-0.29, -0.01, 0.0), (0.29, 0.01, 0.70), rgba=STEEL))
w('        ' + box("dishwasher_door_handle", (-0.15, -0.048, 0.655), (0.15, -0.032, 0.671), rgba=HANDLE))
w('        ' + box("dishwasher_door_handle_post_w", (-0.146, -0.035, 0.657), (-0.134, -0.01, 0.669), cls="articulated_decor", rgba=HANDLE))
w('        ' + box("dishwasher_door_handle_post_e", (0.134, -0.035, 0.657), (0.146, -0.01, 0.669), cls="articulated_decor", rgba=HANDLE))
w('        <site name="dishwasher_door_handle_site" class="marker" pos="0 -0.04 0.663"/>')
w('      </body>')
close_body()
# closed cabinets 0.0..0.6, 0.6..1.2: the sink area (counter top right of the sink)
for i, (x0, x1) in enumerate(((0.0, 0.6), (0.6, 1.2))):
    open_body(f"cabinet_{i}", None)
    counter_top(f"cabinet_{i}", x0, x1 + (0.02 if i == 1 else 0))
    w('      ' + box(f"cabinet_{i}_front", (x0 + 0.01, Y0 - 0.02, 0.1), (x1 - 0.01, Y0, ZT - 0.04), rgba=FRONT))
    if i == 1:
        w('      ' + box("cabinet_1_side_e", (1.19, Y0, 0.0), (1.21, Y1, ZT - 0.04), rgba=WHITE))
    kx = x1 - 0.1 if i == 0 else x0 + 0.1
    w('      ' + box(f"cabinet_{i}_knob", (kx - 0.01, Y0 - 0.05, 0.65), (kx + 0.01, Y0 - 0.02, 0.75), cls="decor", rgba=HANDLE))
    close_body()
w('    <body name="sink_area" childclass="furniture">')
w('      ' + region("sink_area_surface", (0.04, 1.94), (1.16, 2.24), ZT))
w('    </body>')

# ---------------------------------------------------------------- fridge
w("    <!-- fridge on the west wall: x -3.0..-2.35, y 0.4..1.1, 1.75 m tall, door hinged at its south edge -->")
open_body("fridge", None)
for i, (z0, z1) in enumerate(((0.0, 0.9), (0.9, 1.75))):
    w('      ' + box(f"fridge_back_{i}", (-3.0, 0.4, z0), (-2.95, 1.1, z1), rgba=FW))
    w('      ' + box(f"fridge_side_s_{i}", (-2.95, 0.4, z0), (-2.36, 0.45, z1), rgba=FW))
    w('      ' + box(f"fridge_side_n_{i}", (-2.95, 1.05, z0), (-2.36, 1.1, z1), rgba=FW))
w('      ' + box("fridge_base", (-2.95, 0.45, 0.0), (-2.36, 1.05, 0.38), rgba=FW))
w('      ' + box("fridge_ceiling", (-2.95, 0.45, 1.70), (-2.36, 1.05, 1.75), rgba=FW))
w('      ' + box("fridge_floor", (-2.95, 0.45, 0.38), (-2.36, 1.05, 0.40), rgba="0.85 0.9 0.95 1"))
w('      ' + box("fridge_shelf_1", (-2.95, 0.45, 0.76), (-2.38, 1.05, 0.78), rgba="0.8 0.88 0.95 1"))
w('      ' + box("fridge_shelf_2", (-2.95, 0.45, 1.12), (-2.38, 1.05, 1.14), rgba="0.8 0.88 0.95 1"))
w('      ' + region("fridge_bottom_shelf", (-2.72, 0.5), (-2.42, 1.0), 0.40))
w('      ' + region("fridge_middle_shelf", (-2.72, 0.5), (-2.42, 1.0), 0.78))
w('      ' + region("fridge_top_shelf", (-2.72, 0.5), (-2.42, 1.0), 1.14))
w('      <body name="fridge_door" pos="-2.355 0.405 0.02" childclass="articulated">')
w('        <joint name="fridge_door_joint" type="hinge" axis="0 0 -1" range="0 2.0" damping="3" frictionloss="1" armature="0.5"/>')
for i, (z0, z1) in enumerate(((0.0, 0.86), (0.86, 1.72))):
    w('        ' + box(f"fridge_door_panel_{i}", (0.0, 0.0, z0), (0.045, 0.69, z1), rgba=FW))
w('        ' + box("fridge_door_handle", (0.075, 0.62, 0.85), (0.091, 0.636, 1.25), rgba=HANDLE))
w('        ' + box("fridge_door_handle_post_lo", (0.045, 0.622, 0.87), (0.08, 0.634, 0.882), cls="articulated_decor", rgba=HANDLE))
w('        ' + box("fridge_door_handle_post_hi", (0.045, 0.622, 1.218), (0.08, 0.634, 1.23), cls="articulated_decor", rgba=HANDLE))
w('        <site name="fridge_door_handle_site" class="marker" pos="0.083 0.628 1.05"/>')
w('      </body>')
close_body()

# ---------------------------------------------------------------- island
IZ = 0.92
w("    <!-- kitchen island: x -1.5..0.1, y -1.2..-0.4, top 0.92 m, two drawers facing north -->")
for i, (x0, x1, dname) in enumerate(((-1.5, -0.7, "island_drawer_left"), (-0.7, 0.1, "island_drawer_right"))):
    open_body(f"island_{i}", None)
    w('      ' + box(f"island_{i}_top_s", (x0 - (0.02 if i == 0 else 0), -1.22, IZ - 0.04), (x1 + (0.02 if i == 1 else 0), -0.8, IZ), rgba=TOP))
    w('      ' + box(f"island_{i}_top_n", (x0 - (0.02 if i == 0 else 0), -0.8, IZ - 0.04), (x1 + (0.02 if i == 1 else 0), -0.38, IZ), rgba=TOP))
    w('      ' + box(f"island_{i}_base", (x0 + 0.01, -1.2, 0.0), (x1 - 0.01, -0.99, IZ - 0.04), rgba=WOOD))
    w('      ' + box(f"island_{i}_plinth", (x0 + 0.01, -1.15, 0.0), (x1 - 0.01, -0.46, 0.1), cls="decor", rgba=GREY))
    w('      ' + box(f"island_{i}_lower_front", (x0 + 0.01, -0.42, 0.1), (x1 - 0.01, -0.4, 0.68), rgba=FRONT))
    w('      ' + box(f"island_{i}_panel", (x0 if i == 0 else x1 - 0.02, -0.99, 0.1), (x0 + 0.02 if i == 0 else x1, -0.4, IZ - 0.04), cls="decor", rgba=WOOD))
    w('      ' + region(f"island_{'left' if i == 0 else 'right'}_surface", (x0 + 0.04, -1.16), (x1 - 0.04, -0.44), IZ))
    for L in drawer(dname, x0, x1, -0.4, 0.70, 0.86, 0.55, 0.45, 1, "      "):
        w(L)
    close_body()

# ---------------------------------------------------------------- meal table and chairs
TZ = 0.74
w("    <!-- meal table: x 1.3..2.7, y -2.1..-1.3, top 0.74 m; two seats on its north side (persons face south) -->")
open_body("meal_table", None)
w('      ' + box("meal_table_top_w", (1.3, -2.1, TZ - 0.03), (2.0, -1.3, TZ), rgba=WOOD))
w('      ' + box("meal_table_top_e", (2.0, -2.1, TZ - 0.03), (2.7, -1.3, TZ), rgba=WOOD))
for i, (x, y) in enumerate(((1.36, -2.04), (2.64, -2.04), (1.36, -1.36), (2.64, -1.36))):
    w('      ' + box(f"meal_table_leg_{i}", (x - 0.03, y - 0.03, 0.0), (x + 0.03, y + 0.03, TZ - 0.03), rgba=WOOD))
w('      ' + region("meal_table_surface", (1.35, -2.05), (2.65, -1.35), TZ))
# seat frames: x = away from the person ("behind"), y = the person's left, z up
for i, x in enumerate((1.65, 2.35)):
    w(f'      <site name="meal_table_seat_{i}" class="region" pos="{fmt(x, -1.52, TZ)}" size="0.3 0.2 0.002" xyaxes="0 -1 0 1 0 0" rgba="0.9 0.6 0.1 0.25"/>')
close_body()
w('    <body name="island_seats" childclass="furniture">')
w('      <!-- seats on the island\'s south side (persons face north) -->')
for i, x in enumerate((-1.1, -0.3)):
    w(f'      <site name="island_seat_{i}" class="region" pos="{fmt(x, -0.98, IZ)}" size="0.3 0.2 0.002" xyaxes="0 1 0 -1 0 0" rgba="0.9 0.6 0.1 0.25"/>')
w('    </body>')
CH = "0.45 0.3 0.18 1"
for i, x in enumerate((1.65, 2.35)):
    w(f'    <body name="chair_{i}" pos="{fmt(x, -1.12, 0)}" childclass="furniture">')
    w('      ' + box(f"chair_{i}_seat", (-0.21, -0.21, 0.43), (0.21, 0.21, 0.46), rgba=CH))
    for j, (dx, dy) in enumerate(((-0.18, -0.18), (0.18, -0.18), (-0.18, 0.18), (0.18, 0.18))):
        w('      ' + box(f"chair_{i}_leg_{j}", (dx - 0.02, dy - 0.02, 0), (dx + 0.02, dy + 0.02, 0.43), rgba=CH))
    w('      ' + box(f"chair_{i}_back", (-0.21, 0.18, 0.46), (0.21, 0.21, 0.92), rgba=CH))
    w('    </body>')
w('  </worldbody>')
w('')
# furniture never collides with furniture: exclude every pair of furniture bodies at the body
# level (MuJoCo 2.2.2 otherwise enumerates geom pairs of overlapping static bodies every step)
import re
names = ["world"] + re.findall(r'<body name="(\w+)" (?:pos="[^"]*" )?childclass="(?:furniture|articulated)"', "\n".join(out))
w('  <contact>')
w('    <!-- furniture bodies never touch each other: skip them in the broad phase -->')
for i in range(len(names)):
    for j in range(i + 1, len(names)):
        w(f'    <exclude body1="{names[i]}" body2="{names[j]}"/>')
w('  </contact>')
w('')
w('  <!-- tableware and food (generated from scenario/knowledge by the scene builder) -->')
w('  <include file="objects_default.xml"/>')
w('</mujoco>')

open(sys.argv[1], "w").write("\n".join(out) + "\n")
