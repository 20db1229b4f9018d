# The thesis's table-setting experiment (section 7.4, the original tool's description file in
# shared/reference/original-tablesetting-experiment.yaml) with autoexp's episode worker:
#   autoexp run experiments/tablesetting.yaml --episodes 10 --jobs 2
# Every task variance is used by the worker: attendants, dayoftheweek and mealtime make the
# problem (thesis 7.1), object-availability-factor populates the kitchen, allowed-arms
# constrains every plan (with_context valid-arms), meal-seat-amount limits the seats set.
meta-information:
  author: "autoexp"
  email: autoexp@example.org
  website: https://example.org/autoexp
  version: 0.3.0
changelog:
  - author: "Jan Winkler"
    email: winkler@cs.uni-bremen.de
    date: 2016-11-19
    changeset:
      - Moved to new YAML format for experiment description
      - Added meta information and task variances
  - author: "autoexp"
    email: autoexp@example.org
    date: 2026-12-14
    changeset:
      - The tablesetter episode worker (MuJoCo kitchen, generalized plans, episode.db) replaces
        the ROS launch files, SEMREC and the camera and MongoDB helpers
task-variances:
  meal-seat-amount:
    label: "Amount of meal seats to set"
    value-type: [integer, range]
    value-range: [1, 2]
    default: [1, 2]
    distribution: normal
  object-availability-factor:
    label: "Percentage of objects spawned based on how many are required to solve the task"
    value-type: [percentage, range]
    value-range: [0, 3]
    default: [1, 1]
    distribution: normal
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
  - command: ../build/bin/tablesetter
    parameters: [run, --variance]
    append-variance: true
    checklist:
      - name: world
        matchmode: beginswith
        template: "tablesetter: world ready"
        message: "MuJoCo kitchen and robot are ready"
      - name: running
        matchmode: beginswith
        template: "tablesetter: running"
        message: "Started scenario execution"
      - name: done
        matchmode: beginswith
        template: "tablesetter: done"
        message: "Scenario completed, episode.db written"
    quithooks:
      - name: internal-error
        matchmode: contains
        template: "terminate called"
        message: "The worker died of an internal error"
    timeout: 1800
campaign:
  episodes: 10
  jobs: 2
  seed: 20161119
  retries: 0
  grace-period: 5
