# The experience loop's campaign scaled to one session (~1 h on 2 cores here): the 6 batches
# of experiments/tablesetting-learning.yaml, 20 episodes each instead of 100, half of every
# later batch re-running batch-0 seeds and variances (control episodes), so that batch 5 is
# compared with batch 0 on 10 matched tasks. The figures per batch:
#   autoexp run experiments/tablesetting-learning-6x20.yaml
#   autoexp learning-curve --archive runs/tablesetting-learning-6x20/archive.db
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
  episodes: 120
  jobs: 2
  seed: 20261214
  learning:
    batch-episodes: 20
    control-share: 0.5
    timeout: 1800
