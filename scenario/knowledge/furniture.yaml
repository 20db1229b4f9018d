# Semantic map of the kitchen (thesis Figure 1.4): furniture, the places where objects can
# reside (supporting surfaces and container interiors) and how each container opens.
# Names refer to scenario/models/kitchen.xml (sites, joints, bodies); a test checks that every
# number here matches the model. Units: metres, radians; poses in the world frame with every
# container closed.
furniture:
  sink_counter: {label: SinkCounter, height: 0.86}
  island: {label: KitchenIsland, height: 0.92}
  meal_table: {label: MealTable, height: 0.74}
  fridge: {label: Fridge, height: 1.75}

# How containers open. `kind` prismatic (drawer) or revolute (door); `axis` and `anchor` (a
# point on the axis) as in the model; `range` the joint limits (closed at the lower one);
# `handle` the handle's grasp frame on the moving `body` (position, gripper `approach`
# direction and finger `closing` direction, closed state); `open-degree` the normalised
# opening (0 closed .. 1 fully open) from which the inside is accessible and visible;
# `self-closing` (doors on cam hinges): `below` that degree the hinge pulls the door shut with
# `torque` (N m) — the world applies it, and a robot closing the door may let go there.
containers:
  cupboard:
    label: Cupboard
    furniture: sink_counter
    kind: revolute
    joint: cupboard_door_joint
    body: cupboard_door
    axis: [0, 0, 1]
    anchor: [-1.805, 1.88, 0.11]
    range: [0, 2.0]
    handle: {site: cupboard_door_handle_site, position: [-2.225, 1.843, 0.65], approach: [0, 1, 0], closing: [1, 0, 0]}
    open-degree: 0.6
    self-closing: {below: 0.15, torque: 4.0}
  drawer_sink_top:
    label: Drawer
    furniture: sink_counter
    kind: prismatic
    joint: drawer_sink_top_joint
    body: drawer_sink_top
    axis: [0, -1, 0]
    anchor: [-1.5, 1.9, 0.68]
    range: [0, 0.34]
    handle: {site: drawer_sink_top_handle_site, position: [-1.5, 1.855, 0.764], approach: [0, 1, 0], closing: [0, 0, 1]}
    open-degree: 0.6
  drawer_sink_middle:
    label: Drawer
    furniture: sink_counter
    kind: prismatic
    joint: drawer_sink_middle_joint
    body: drawer_sink_middle
    axis: [0, -1, 0]
    anchor: [-1.5, 1.9, 0.46]
    range: [0, 0.4]
    handle: {site: drawer_sink_middle_handle_site, position: [-1.5, 1.855, 0.6], approach: [0, 1, 0], closing: [0, 0, 1]}
    open-degree: 0.6
  drawer_sink_bottom:
    label: Drawer
    furniture: sink_counter
    kind: prismatic
    joint: drawer_sink_bottom_joint
    body: drawer_sink_bottom
    axis: [0, -1, 0]
    anchor: [-1.5, 1.9, 0.12]
    range: [0, 0.46]
    handle: {site: drawer_sink_bottom_handle_site, position: [-1.5, 1.855, 0.37], approach: [0, 1, 0], closing: [0, 0, 1]}
    open-degree: 0.6
  dishwasher:
    label: Dishwasher
    furniture: sink_counter
    kind: revolute
    joint: dishwasher_door_joint
    body: dishwasher_door
    axis: [1, 0, 0]
    anchor: [-0.3, 1.89, 0.11]
    range: [0, 1.5708]
    handle: {site: dishwasher_door_handle_site, position: [-0.3, 1.85, 0.773], approach: [0, 1, 0], closing: [0, 0, 1]}
    open-degree: 0.5  # the drop-down door at 45°: the rack is seen and reached over it
  fridge:
    label: Fridge
    furniture: fridge
    kind: revolute
    joint: fridge_door_joint
    body: fridge_door
    axis: [0, 0, -1]
    anchor: [-2.355, 0.405, 0.02]
    range: [0, 2.0]
    handle: {site: fridge_door_handle_site, position: [-2.272, 1.033, 1.07], approach: [-1, 0, 0], closing: [0, 1, 0]}
    open-degree: 0.6
    self-closing: {below: 0.15, torque: 4.0}
  island_drawer_left:
    label: Drawer
    furniture: island
    kind: prismatic
    joint: island_drawer_left_joint
    body: island_drawer_left
    axis: [0, 1, 0]
    anchor: [-1.1, -0.4, 0.7]
    range: [0, 0.45]
    handle: {site: island_drawer_left_handle_site, position: [-1.1, -0.355, 0.812], approach: [0, -1, 0], closing: [0, 0, 1]}
    open-degree: 0.6
  island_drawer_right:
    label: Drawer
    furniture: island
    kind: prismatic
    joint: island_drawer_right_joint
    body: island_drawer_right
    axis: [0, 1, 0]
    anchor: [-0.3, -0.4, 0.7]
    range: [0, 0.45]
    handle: {site: island_drawer_right_handle_site, position: [-0.3, -0.355, 0.812], approach: [0, -1, 0], closing: [0, 0, 1]}
    open-degree: 0.6

# Places where objects can reside. `site` is a box site of the model: its centre lies on the
# supporting surface and its half extents `extent` (x, y) bound where object centres may go
# (inside a container the site moves with the drawer). `clearance` is the largest object height that
# fits; `container` is empty for open surfaces. Counter tops and fridge shelves hold things in
# their front 0.30 m (as the island does): behind that band an object lies 0.75–0.95 m from
# the nearest free floor, beyond the arm's reach from any base pose, so no experience could
# teach the robot where to stand for it. Drawers hold things in their front 0.28 m (a cutlery
# insert): from the floor in front of the pulled-out drawer the arm reaches no deeper (top
# grasps succeeded 0.5-0.8 of the time from 0.60-0.70 m, 0.02 from 0.80 m).
locations:
  sink_area: {label: SinkArea, furniture: sink_counter, site: sink_area_surface, extent: [0.56, 0.15], clearance: 0.6}
  sink_counter_left: {label: CounterTop, furniture: sink_counter, site: sink_counter_left_surface, extent: [0.26, 0.15], clearance: 0.6}
  sink_counter_middle: {label: CounterTop, furniture: sink_counter, site: sink_counter_middle_surface, extent: [0.26, 0.15], clearance: 0.6}
  island_left: {label: KitchenIsland, furniture: island, site: island_left_surface, extent: [0.36, 0.15], clearance: 0.6}
  island_right: {label: KitchenIsland, furniture: island, site: island_right_surface, extent: [0.36, 0.15], clearance: 0.6}
  meal_table: {label: MealTable, furniture: meal_table, site: meal_table_surface, extent: [0.65, 0.35], clearance: 0.6}
  cupboard_bottom_shelf: {label: Cupboard, furniture: sink_counter, site: cupboard_bottom_shelf, extent: [0.26, 0.235], container: cupboard, clearance: 0.31}
  cupboard_top_shelf: {label: Cupboard, furniture: sink_counter, site: cupboard_top_shelf, extent: [0.26, 0.23], container: cupboard, clearance: 0.33}
  drawer_sink_top: {label: Drawer, furniture: sink_counter, site: drawer_sink_top_interior, extent: [0.245, 0.11], container: drawer_sink_top, clearance: 0.1}
  drawer_sink_middle: {label: Drawer, furniture: sink_counter, site: drawer_sink_middle_interior, extent: [0.245, 0.11], container: drawer_sink_middle, clearance: 0.18}
  drawer_sink_bottom: {label: Drawer, furniture: sink_counter, site: drawer_sink_bottom_interior, extent: [0.245, 0.11], container: drawer_sink_bottom, clearance: 0.3}
  # (The dishwasher's rack is no location: behind the drop-down door it lies out of the arm's
  # reach from any base pose, and the open door blocks the way along the counter.)
  fridge_bottom_shelf: {label: Fridge, furniture: fridge, site: fridge_bottom_shelf, extent: [0.15, 0.25], container: fridge, clearance: 0.34}
  fridge_middle_shelf: {label: Fridge, furniture: fridge, site: fridge_middle_shelf, extent: [0.15, 0.25], container: fridge, clearance: 0.32}
  fridge_top_shelf: {label: Fridge, furniture: fridge, site: fridge_top_shelf, extent: [0.15, 0.25], container: fridge, clearance: 0.52}
  island_drawer_left: {label: Drawer, furniture: island, site: island_drawer_left_interior, extent: [0.345, 0.11], container: island_drawer_left, clearance: 0.15}
  island_drawer_right: {label: Drawer, furniture: island, site: island_drawer_right_interior, extent: [0.345, 0.11], container: island_drawer_right, clearance: 0.15}

# Counters a meal table can be set on (thesis 1.2: all three can be), with their seats (sites
# whose frames are described in seat_places.yaml).
tables:
  meal_table: {locations: [meal_table], seats: [meal_table_seat_0, meal_table_seat_1]}
  island: {locations: [island_left, island_right], seats: [island_seat_0, island_seat_1]}
