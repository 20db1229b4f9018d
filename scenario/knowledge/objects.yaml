# Object types: semantic properties, geometry and grasps. The scene builder makes every MuJoCo
# object from this file (single source of truth for the MJCF, the perception results and the
# plans). Units: metres, kilograms. Object frame: bottom centre, x along the long side, z up.
#
#   label        the type name used in designators, as in the thesis ("Cup", "ButterKnife")
#   category     tableware | cutlery | food | perishable | decoration | misc | obstacle
#   shape        what perception reports: cylinder | flat | round | elongated | box
#   color        colour name and RGB (0..1) as perception reports it
#   dimensions   bounding box (x, y, z)
#   shared       one per table however many persons need it (food packages)
#   two-handed   needs both arms
#   collision    boxes (pos = centre, size = half extents) in geom group 3; resting boxes do not
#                drift in MuJoCo 2.2.2 (cylinders do)
#   visual       MJCF primitives (contype 0) in geom group 2: type, pos, size [, fromto, rgba]
#   grasps       TCP targets in the object frame: `position`, `approach` (TCP +x, the direction
#                the gripper moves in to grasp), `closing` (TCP +y, the fingers' direction),
#                `width` (object width between the fingers), `symmetry` (the grasp may be
#                rotated about the object's z axis by multiples of 360/symmetry degrees; 0 = any
#                angle), `pregrasp` (distance back along the approach before the final motion).
#                The robot's finger pads reach 0.01 beyond the TCP; the palm face is 0.05 behind it.
types:
  cup:
    label: Cup
    category: tableware
    shape: cylinder
    color: {name: blue, rgb: [0.2, 0.42, 0.8]}
    mass: 0.25
    dimensions: [0.09, 0.074, 0.09]
    collision:
      - {pos: [0, 0, 0.045], size: [0.035, 0.035, 0.045]}
      - {pos: [0.046, 0, 0.05], size: [0.01, 0.005, 0.024]}
    visual:
      - {type: cylinder, pos: [0, 0, 0.045], size: [0.037, 0.045], rgba: [0.2, 0.42, 0.8, 1]}
      - {type: cylinder, pos: [0, 0, 0.0905], size: [0.032, 0.001], rgba: [0.12, 0.2, 0.35, 1]}
      - {type: capsule, fromto: [0.037, 0, 0.075, 0.053, 0, 0.065], size: [0.006], rgba: [0.2, 0.42, 0.8, 1]}
      - {type: capsule, fromto: [0.053, 0, 0.065, 0.053, 0, 0.035], size: [0.006], rgba: [0.2, 0.42, 0.8, 1]}
      - {type: capsule, fromto: [0.053, 0, 0.035, 0.037, 0, 0.025], size: [0.006], rgba: [0.2, 0.42, 0.8, 1]}
    grasps:
      - {name: top, position: [0, 0, 0.06], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.07, symmetry: 0, pregrasp: 0.1}
      - {name: side, position: [0, 0, 0.05], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.07, symmetry: 1, pregrasp: 0.1}
      - {name: side_y, position: [0, 0, 0.05], approach: [0, 1, 0], closing: [1, 0, 0], width: 0.07, symmetry: 2, pregrasp: 0.1}
      - {name: handle, position: [0.048, 0, 0.05], approach: [-1, 0, 0], closing: [0, 1, 0], width: 0.01, symmetry: 1, pregrasp: 0.08}
  glass:
    label: Glass
    category: tableware
    shape: cylinder
    color: {name: transparent, rgb: [0.8, 0.9, 0.95]}
    mass: 0.2
    dimensions: [0.066, 0.066, 0.11]
    collision:
      - {pos: [0, 0, 0.055], size: [0.031, 0.031, 0.055]}
    visual:
      - {type: cylinder, pos: [0, 0, 0.055], size: [0.033, 0.055], rgba: [0.78, 0.88, 0.95, 0.6]}
    grasps:
      - {name: top, position: [0, 0, 0.08], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.062, symmetry: 0, pregrasp: 0.1}
      - {name: side, position: [0, 0, 0.06], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.062, symmetry: 0, pregrasp: 0.1}
  plate:
    label: Plate
    category: tableware
    shape: flat
    color: {name: white, rgb: [0.96, 0.96, 0.94]}
    mass: 0.4
    dimensions: [0.24, 0.24, 0.025]
    collision:
      - {pos: [0, 0, 0.005], size: [0.11, 0.11, 0.005]}
      - {pos: [0.114, 0, 0.0175], size: [0.006, 0.12, 0.0075]}
      - {pos: [-0.114, 0, 0.0175], size: [0.006, 0.12, 0.0075]}
      - {pos: [0, 0.114, 0.0175], size: [0.108, 0.006, 0.0075]}
      - {pos: [0, -0.114, 0.0175], size: [0.108, 0.006, 0.0075]}
    visual:
      - {type: cylinder, pos: [0, 0, 0.0125], size: [0.12, 0.0125], rgba: [0.96, 0.96, 0.94, 1]}
      - {type: cylinder, pos: [0, 0, 0.0252], size: [0.085, 0.0003], rgba: [0.84, 0.84, 0.82, 1]}
    grasps:
      - {name: rim, position: [0.114, 0, 0.025], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.012, symmetry: 4, pregrasp: 0.08}
  bowl:
    label: Bowl
    category: tableware
    shape: round
    color: {name: orange, rgb: [0.85, 0.35, 0.15]}
    mass: 0.3
    dimensions: [0.144, 0.144, 0.065]
    collision:
      - {pos: [0, 0, 0.005], size: [0.058, 0.058, 0.005]}
      - {pos: [0.066, 0, 0.0375], size: [0.004, 0.07, 0.0275]}
      - {pos: [-0.066, 0, 0.0375], size: [0.004, 0.07, 0.0275]}
      - {pos: [0, 0.066, 0.0375], size: [0.062, 0.004, 0.0275]}
      - {pos: [0, -0.066, 0.0375], size: [0.062, 0.004, 0.0275]}
    visual:
      - {type: cylinder, pos: [0, 0, 0.0325], size: [0.072, 0.0325], rgba: [0.85, 0.35, 0.15, 1]}
      - {type: cylinder, pos: [0, 0, 0.0651], size: [0.064, 0.0003], rgba: [0.95, 0.9, 0.8, 1]}
    grasps:
      - {name: rim, position: [0.066, 0, 0.065], approach: [0, 0, -1], closing: [1, 0, 0], width: 0.008, symmetry: 4, pregrasp: 0.08}
  spoon:
    label: Spoon
    category: cutlery
    shape: elongated
    color: {name: silver, rgb: [0.72, 0.73, 0.75]}
    mass: 0.04
    dimensions: [0.16, 0.034, 0.012]
    collision:
      - {pos: [0, 0, 0.006], size: [0.08, 0.017, 0.006]}
    visual:
      - {type: ellipsoid, pos: [0.05, 0, 0.006], size: [0.03, 0.017, 0.005], rgba: [0.72, 0.73, 0.75, 1]}
      - {type: capsule, fromto: [-0.078, 0, 0.006, 0.02, 0, 0.006], size: [0.0055], rgba: [0.72, 0.73, 0.75, 1]}
    grasps:
      - {name: top, position: [-0.04, 0, 0.015], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.034, symmetry: 2, pregrasp: 0.08}
  fork:
    label: Fork
    category: cutlery
    shape: elongated
    color: {name: silver, rgb: [0.72, 0.73, 0.75]}
    mass: 0.04
    dimensions: [0.18, 0.026, 0.01]
    collision:
      - {pos: [0, 0, 0.005], size: [0.09, 0.013, 0.005]}
    visual:
      - {type: box, pos: [0.06, 0, 0.003], size: [0.03, 0.013, 0.0025], rgba: [0.72, 0.73, 0.75, 1]}
      - {type: capsule, fromto: [-0.088, 0, 0.005, 0.03, 0, 0.005], size: [0.005], rgba: [0.72, 0.73, 0.75, 1]}
    grasps:
      - {name: top, position: [-0.045, 0, 0.015], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.026, symmetry: 2, pregrasp: 0.08}
  butter_knife:
    label: ButterKnife
    category: cutlery
    shape: elongated
    color: {name: silver, rgb: [0.72, 0.73, 0.75]}
    mass: 0.05
    dimensions: [0.19, 0.022, 0.01]
    collision:
      - {pos: [0, 0, 0.005], size: [0.095, 0.011, 0.005]}
    visual:
      - {type: box, pos: [0.045, 0, 0.003], size: [0.05, 0.01, 0.0025], rgba: [0.72, 0.73, 0.75, 1]}
      - {type: box, pos: [-0.05, 0, 0.005], size: [0.045, 0.008, 0.005], rgba: [0.3, 0.22, 0.15, 1]}
    grasps:
      - {name: top, position: [-0.05, 0, 0.015], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.022, symmetry: 2, pregrasp: 0.08}
  fish_knife:
    label: FishKnife
    category: cutlery
    shape: elongated
    color: {name: silver, rgb: [0.72, 0.73, 0.75]}
    mass: 0.06
    dimensions: [0.21, 0.028, 0.01]
    collision:
      - {pos: [0, 0, 0.005], size: [0.105, 0.014, 0.005]}
    visual:
      - {type: box, pos: [0.05, 0, 0.003], size: [0.055, 0.0135, 0.0025], rgba: [0.72, 0.73, 0.75, 1]}
      - {type: box, pos: [-0.055, 0, 0.005], size: [0.05, 0.008, 0.005], rgba: [0.72, 0.73, 0.75, 1]}
    grasps:
      - {name: top, position: [-0.055, 0, 0.015], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.028, symmetry: 2, pregrasp: 0.08}
  muesli_box:
    label: MuesliBox
    category: food
    shape: box
    color: {name: yellow, rgb: [0.95, 0.78, 0.15]}
    mass: 0.5
    dimensions: [0.19, 0.065, 0.28]
    shared: true
    collision:
      - {pos: [0, 0, 0.14], size: [0.095, 0.0325, 0.14]}
    visual:
      - {type: box, pos: [0, 0, 0.14], size: [0.095, 0.0325, 0.14], rgba: [0.95, 0.78, 0.15, 1]}
      - {type: box, pos: [0, 0, 0.2], size: [0.07, 0.0327, 0.04], rgba: [0.8, 0.2, 0.15, 1]}
    grasps:
      - {name: top, position: [0, 0, 0.25], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.065, symmetry: 2, pregrasp: 0.1}
      - {name: end, position: [-0.085, 0, 0.18], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.065, symmetry: 2, pregrasp: 0.1}
  milk_box:
    label: MilkBox
    category: perishable
    shape: box
    color: {name: white, rgb: [0.97, 0.97, 0.97]}
    mass: 1.05
    dimensions: [0.07, 0.07, 0.206]
    shared: true
    collision:
      - {pos: [0, 0, 0.0975], size: [0.035, 0.035, 0.0975]}
    visual:
      - {type: box, pos: [0, 0, 0.0975], size: [0.035, 0.035, 0.0975], rgba: [0.97, 0.97, 0.97, 1]}
      - {type: box, pos: [0, 0, 0.06], size: [0.0352, 0.0352, 0.025], rgba: [0.2, 0.45, 0.85, 1]}
      - {type: capsule, fromto: [0, -0.035, 0.2, 0, 0.035, 0.2], size: [0.006], rgba: [0.97, 0.97, 0.97, 1]}
    grasps:
      - {name: side, position: [0, 0, 0.12], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.07, symmetry: 4, pregrasp: 0.1}
      - {name: top, position: [0, 0, 0.165], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.07, symmetry: 4, pregrasp: 0.1}
  # clutter that occupies seat areas and counters
  napkin_holder:
    label: NapkinHolder
    category: decoration
    shape: box
    color: {name: green, rgb: [0.3, 0.6, 0.3]}
    mass: 0.3
    dimensions: [0.12, 0.05, 0.08]
    collision:
      - {pos: [0, 0, 0.04], size: [0.06, 0.025, 0.04]}
    visual:
      - {type: box, pos: [0, 0, 0.04], size: [0.06, 0.025, 0.04], rgba: [0.3, 0.6, 0.3, 1]}
      - {type: box, pos: [0, 0, 0.085], size: [0.05, 0.004, 0.012], rgba: [0.98, 0.98, 0.98, 1]}
    grasps:
      - {name: top, position: [0, 0, 0.05], approach: [0, 0, -1], closing: [0, 1, 0], width: 0.05, symmetry: 2, pregrasp: 0.1}
  vase:
    label: Vase
    category: decoration
    shape: cylinder
    color: {name: red, rgb: [0.7, 0.15, 0.2]}
    mass: 0.6
    dimensions: [0.08, 0.08, 0.22]
    collision:
      - {pos: [0, 0, 0.11], size: [0.036, 0.036, 0.11]}
    visual:
      - {type: cylinder, pos: [0, 0, 0.11], size: [0.04, 0.11], rgba: [0.7, 0.15, 0.2, 1]}
      - {type: sphere, pos: [0, 0, 0.25], size: [0.035], rgba: [0.95, 0.85, 0.2, 1]}
    grasps:
      - {name: side, position: [0, 0, 0.14], approach: [1, 0, 0], closing: [0, 1, 0], width: 0.072, symmetry: 0, pregrasp: 0.1}
  newspaper:
    label: Newspaper
    category: misc
    shape: flat
    color: {name: grey, rgb: [0.85, 0.85, 0.82]}
    mass: 0.2
    dimensions: [0.3, 0.22, 0.012]
    collision:
      - {pos: [0, 0, 0.006], size: [0.15, 0.11, 0.006]}
    visual:
      - {type: box, pos: [0, 0, 0.006], size: [0.15, 0.11, 0.006], rgba: [0.86, 0.86, 0.83, 1]}
      - {type: box, pos: [0.02, 0.03, 0.0122], size: [0.1, 0.06, 0.0002], rgba: [0.35, 0.35, 0.38, 1]}
    grasps: []
  # floor obstacles
  laundry_basket:
    label: LaundryBasket
    category: obstacle
    shape: box
    color: {name: blue, rgb: [0.3, 0.5, 0.75]}
    mass: 3.0
    dimensions: [0.5, 0.36, 0.3]
    collision:
      - {pos: [0, 0, 0.15], size: [0.25, 0.18, 0.15]}
    visual:
      - {type: box, pos: [0, 0, 0.15], size: [0.25, 0.18, 0.15], rgba: [0.3, 0.5, 0.75, 1]}
      - {type: box, pos: [0, 0, 0.3], size: [0.22, 0.15, 0.002], rgba: [0.9, 0.88, 0.8, 1]}
    grasps: []
  cardboard_box:
    label: CardboardBox
    category: obstacle
    shape: box
    color: {name: brown, rgb: [0.65, 0.5, 0.32]}
    mass: 2.0
    dimensions: [0.44, 0.34, 0.36]
    collision:
      - {pos: [0, 0, 0.18], size: [0.22, 0.17, 0.18]}
    visual:
      - {type: box, pos: [0, 0, 0.18], size: [0.22, 0.17, 0.18], rgba: [0.65, 0.5, 0.32, 1]}
      - {type: box, pos: [0, 0, 0.36], size: [0.03, 0.171, 0.001], rgba: [0.85, 0.75, 0.5, 1]}
    grasps: []
