# How an episode's kitchen is populated from the task variance (scenario/world scene sampler),
# so that objects are not always where expected, base poses matter and placements can fail.
# Units: metres, radians, seconds of simulated time.

# instances of each needed object type = round(object-availability-factor x needed count);
# the factor comes from the variance (default 1)
availability-factor: 1.0
# an object starts at a location it does not usually reside at (any location it fits in)
unusual-place-probability: 0.15
# objects at usual places lie around the region's centre with this spread (std. dev., m),
# clamped to the region; unusual places are sampled uniformly
position-noise: 0.06
# extra objects of types no task needs (distractors), each type independently
distractor-probability: 0.3
distractor-types: [cup, glass, plate, bowl, spoon, fork, butter_knife, fish_knife]
# clutter on tables and counters, possibly inside seat areas (placements can fail)
clutter:
  count: [0, 3]
  types: [napkin_holder, vase, newspaper]
  locations: [meal_table, island_left, island_right, sink_area]
  # probability that a clutter item is put inside a seat area of the table being set
  seat-area-probability: 0.4
# floor obstacles in free floor areas (navigation and base poses must avoid them)
floor-obstacles:
  count: [0, 2]
  types: [laundry_basket, cardboard_box]
  # rectangles [x0, y0, x1, y1] of free floor where obstacles may stand
  areas:
    - [-1.7, 0.3, 0.9, 1.2]
    - [0.6, -0.9, 2.7, 1.3]
    - [-1.8, -2.3, 1.0, -1.45]
  # no obstacle within this distance (plus its half diagonal) of the robot's start pose;
  # in front of furniture one may stand (where to stand stays a question)
  keep-clear-radius: 0.9
# chairs at the meal table: pulled out from the table (m), shifted sideways (m), turned (rad).
# The table stands against the south wall with its seats 0.22 m from its north edge, so the
# robot reaches them only from between chair and table: pulled out by less than ~0.75 m the
# chairs leave no base pose within reach (where to stand stays a question: a chair, its back
# and the table legs are in the way of many).
chairs:
  pull-out: [0.75, 1.25]
  lateral: [-0.08, 0.08]
  yaw: [-0.25, 0.25]
# the robot starts here (x, y, yaw) with its arms in the park pose
robot-start: [0.0, 0.0, 0.0]
# simulated time the scene settles before the episode starts
settle-time: 0.4
