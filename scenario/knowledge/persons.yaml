# Meal participants and their preferences (thesis Table 1.1a). Per person, day type and meal:
# the dishes they have, or `eats-out` (they get no tasks). `seat` is where the person usually
# sits: the index of a seat of the table being set (furniture.yaml `tables`).
day-types:
  workday: [monday, tuesday, wednesday, thursday, friday]
  weekend: [saturday, sunday]
meals: [breakfast, lunch, dinner]
persons:
  tim:
    seat: 0
    workday:
      breakfast: [muesli, coffee]
      lunch: eats-out
      dinner: [bread]
    weekend:
      breakfast: [muesli, coffee]
      lunch: [fish]
      dinner: [bread]
  mary:
    seat: 1
    workday:
      breakfast: [bread, coffee]
      lunch: [soup]
      dinner: [bread]
    weekend:
      breakfast: [muesli, tea]
      lunch: [fish]
      dinner: [bread]
