# Problem generator for table-setting tasks (thesis 7.1, Algorithm 7.11): a week day and a meal
# are drawn uniformly, then the guests by the rules the thesis states:
#   - tim and mary never have lunch together on workdays (one of them, uniformly);
#   - on workdays they meet at breakfast or dinner with probability 0.2, on weekends with 0.5
#     (otherwise one of them comes, uniformly);
#   - at least one guest is present at every meal.
# NOTE: the printed Algorithm 7.11 keeps each guest independently when (random 10) >= 5 on
# workdays and >= 2 on weekends, i.e. with probability 5/10 resp. 8/10, so both come in 25%
# resp. 64% of the meals (and it re-draws one guest when nobody is kept). That contradicts the
# stated 20% / 50%; autoexp implements the stated rules, as the issue asks.
guests: [mary, tim]
days: [monday, tuesday, wednesday, thursday, friday, saturday, sunday]
meals: [breakfast, lunch, dinner]
meet-probability: {workday: 0.2, weekend: 0.5}
never-together: [{day-type: workday, meal: lunch}]
# the table is set at this table (furniture.yaml `tables`) unless the variance says otherwise
table: meal_table
