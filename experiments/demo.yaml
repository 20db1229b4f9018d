# A small campaign of real child processes, to see the supervisor at work:
#   autoexp run experiments/demo.yaml
meta-information:
  author: "autoexp"
  email: autoexp@example.org
  website: https://example.org/autoexp
  version: 0.1.0
changelog:
  - author: "autoexp"
    email: autoexp@example.org
    date: 2026-12-14
    changeset:
      - First demo experiment
task-variances:
  attendants:
    label: "Meal attendants"
    value-type: [multiple-choice]
    items: [["Mary", mary], ["Tim", tim]]
    allow-empty: false
    default: [tim]
    mean-amount: 1
  mealtime:
    label: "Meal time"
    value-type: [choice]
    items: [["Breakfast", breakfast], ["Lunch", lunch], ["Dinner", dinner]]
    default: [breakfast]
  object-availability-factor:
    label: "Share of required objects spawned"
    value-type: [percentage, range]
    value-range: [0, 2]
    default: 1
    distribution: normal
workers:
  - command: demo/fake-robot.sh
    append-variance: true
    checklist:
      - name: ready
        matchmode: beginswith
        template: "fake-robot: world ready"
        message: "world is ready"
      - name: done
        matchmode: contains
        template: "fake-robot: done"
        message: "episode finished"
    quithooks:
      - name: lost-connection
        matchmode: contains
        template: "ERROR lost connection"
        message: "the simulator went away"
    timeout: 30
cleaners:
  - command: demo/clean.sh
    checklist:
      - name: cleaned
        matchmode: match
        template: "cleanup done"
campaign:
  episodes: 12
  jobs: 2
  seed: 20161119
  retries: 1
  grace-period: 2
