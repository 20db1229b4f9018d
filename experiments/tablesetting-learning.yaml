# The experience loop's campaign (issue 8, thesis 5.5-5.7, 7.2): 6 batches of 100
# table-setting episodes of the real tablesetter worker (MuJoCo kitchen, OMPL arm motions).
# Batch 0 runs on the heuristic priors; after every batch `autoexp learn` builds a model
# version from all earlier batches (residence priors, J48/REPTree expectation models, MMVG
# base-pose costmaps, failure strategies, prototypical experience) and the next batch's
# workers get it as AUTOEXP_MODELS. Half of every later batch re-runs batch-0 seeds and
# variances (control episodes), so batches are compared on 50 matched tasks (2 h – 2 h 30 min alone
# on 2 cores here; the 6 x 50 file gives 25 in half the time):
#   autoexp run experiments/tablesetting-learning.yaml
#   autoexp status --archive runs/tablesetting-learning/archive.db
#   autoexp report --archive runs/tablesetting-learning/archive.db --out report.html
# A scaled-down run (3 batches x 10): copy this file with episodes: 30 and batch-episodes: 10.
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
  episodes: 600
  jobs: 2
  seed: 20261214
  learning:
    batch-episodes: 100
    control-share: 0.5
    timeout: 1800
