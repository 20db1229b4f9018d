# A small table-setting campaign of the deterministic test worker (tests/experimenter/
# morning_worker.cpp): the thesis's task variances, the worker found on PATH (autoexp puts
# its own bin directory first), a checklist line per episode.
meta-information:
  author: "autoexp tests"
  email: "tests@autoexp <b>&amp; \"friends\"</b>"
  version: 1.0.0
task-variances:
  allowed-arms:
    label: "Arms the PR2 is allowed to use"
    value-type: [multiple-choice]
    items: [["Left", left], ["Right", right]]
    allow-empty: false
    default: [left, right]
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
  - command: morning_worker
    checklist:
    - name: done
      matchmode: match
      template: "worker: done"
    timeout: 60
campaign:
  episodes: 24
  jobs: 2
  seed: 20240607
