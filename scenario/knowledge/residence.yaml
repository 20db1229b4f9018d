# Where objects usually reside (thesis 4.3.5 possible-residence-locations), in priority order
# with prior probabilities (they sum to 1 per entry). A type without its own entry uses its
# category's ("perishable items reside in the fridge"). Locations are those of furniture.yaml.
# The plans' heuristic prior searches these first, then every other location the object fits
# in (unusual places, in the order of furniture.yaml `locations`) with `unusual-prior` each.
categories:
  perishable:
    - {location: fridge_middle_shelf, prior: 0.6}
    - {location: fridge_bottom_shelf, prior: 0.25}
    - {location: fridge_top_shelf, prior: 0.15}
  cutlery:
    - {location: drawer_sink_top, prior: 0.65}
    - {location: island_drawer_left, prior: 0.35}
  tableware:
    - {location: cupboard_top_shelf, prior: 0.6}
    - {location: cupboard_bottom_shelf, prior: 0.4}
  food:
    - {location: island_left, prior: 0.5}
    - {location: sink_counter_left, prior: 0.5}
  decoration:
    - {location: meal_table, prior: 0.6}
    - {location: island_right, prior: 0.4}
  misc:
    - {location: island_right, prior: 0.5}
    - {location: meal_table, prior: 0.5}
types:
  cup:
    - {location: cupboard_top_shelf, prior: 0.5}
    - {location: sink_area, prior: 0.3}
    - {location: cupboard_bottom_shelf, prior: 0.2}
  plate:
    - {location: cupboard_bottom_shelf, prior: 0.7}
    - {location: cupboard_top_shelf, prior: 0.3}
  bowl:
    - {location: cupboard_top_shelf, prior: 0.5}
    - {location: cupboard_bottom_shelf, prior: 0.3}
    - {location: island_right, prior: 0.2}
  muesli_box:
    - {location: island_left, prior: 0.5}
    - {location: sink_counter_left, prior: 0.3}
    - {location: cupboard_bottom_shelf, prior: 0.2}
unusual-prior: 0.01
