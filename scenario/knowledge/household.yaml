# Where this simulated household really keeps its things: the world's scene sampler draws the
# objects' start places from here (then, with scene.yaml's unusual-place probability, anywhere
# else they fit). The robot never reads this file: it searches by residence.yaml, generic
# knowledge of kitchens, which is right about some objects and wrong about others here. That
# difference is what experience has to find out (thesis 7.2: "was the object found in the
# past? search there again"). Same form as residence.yaml; a type or category without an entry
# is kept where residence.yaml says.
categories:
  cutlery:
    - {location: island_drawer_left, prior: 0.7}
    - {location: drawer_sink_top, prior: 0.3}
  tableware:
    - {location: island_right, prior: 0.6}
    - {location: sink_counter_middle, prior: 0.4}
  food:
    - {location: sink_counter_left, prior: 0.8}
    - {location: island_left, prior: 0.2}
  perishable:
    - {location: fridge_top_shelf, prior: 0.7}
    - {location: fridge_middle_shelf, prior: 0.3}
types:
  cup:
    - {location: sink_area, prior: 0.7}
    - {location: sink_counter_middle, prior: 0.3}
  plate:
    - {location: island_right, prior: 0.7}
    - {location: sink_counter_middle, prior: 0.3}
  bowl:
    - {location: island_right, prior: 0.6}
    - {location: sink_area, prior: 0.4}
  muesli_box:
    - {location: sink_counter_left, prior: 0.8}
    - {location: island_left, prior: 0.2}
