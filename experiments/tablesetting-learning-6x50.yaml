# The experience loop's campaign at half the size of experiments/tablesetting-learning.yaml
# (~35 min on 2 cores here): 6 batches of 50 episodes, half of every later batch re-running
# batch-0 seeds and variances (control episodes). Batch 5 is then compared with batch 0 on 25
# matched tasks, half of the 6 x 100 campaign's 50, in half its time.
#   autoexp run experiments/tablesetting-learning-6x50.yaml
#   autoexp learning-curve --archive runs/tablesetting-learning-6x50/archive.db
meta-information:
  author: "autoexp"
  email: autoexp@example.org
  version: 0.1.0
changelog:
  - author: "autoexp"
    email: autoexp@example.org
    date: 2026-12-14
    changeset:
      - The learning campaign of the experience loop
task-variances:
  attendants:
    label: "Meal attendants"
    value-type: [multiple-choice]
    items: [["Mary", mary], ["Tim", tim]]
    allow-empty: false
    default: [tim]
    mean-amount: 1
  dayoftheweek:
    label: "Day of the week"
    value-type: [choice]
    items: [["Monday", monday], ["Tuesday", tuesday], ["Wednesday", wednesday], ["Thursday", thursday], ["Friday", friday], ["Saturday", saturday], ["Sunday", sunday]]
    default: [monday]
  mealtime:
    label: "Meal time"
    value-type: [choice]
    items: [["Breakfast", breakfast], ["Lunch", lunch], ["Dinner", dinner]]
    default: [breakfast]
workers:
  - command: tablesetter
    parameters: [run]
    checklist:
      - name: done
        matchmode: beginswith
        template: "tablesetter: done"
        message: "episode finished, episode.db complete"
    timeout: 900
campaign:
  episodes: 300
  jobs: 2
  seed: 20261214
  learning:
    batch-episodes: 50
    control-share: 0.5
    timeout: 1800
