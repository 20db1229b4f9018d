# One evening of the experience loop: 3 batches of 26 episodes (~1 h on 2 cores here), half
# of every later batch re-running batch-0 seeds and variances. The full campaign and what it
# does: experiments/tablesetting-learning.yaml; the figures per batch:
#   autoexp learning-curve --archive runs/tablesetting-learning-evening/archive.db
#
# The experience loop's campaign (issue 8, thesis 5.5-5.7, 7.2): 6 batches of 100
# table-setting episodes of the real tablesetter worker (MuJoCo kitchen, OMPL arm motions).
# Batch 0 runs on the heuristic priors; after every batch `autoexp learn` builds a model
# version from all earlier batches (residence priors, J48/REPTree expectation models, MMVG
# base-pose costmaps, failure strategies, prototypical experience) and the next batch's
# workers get it as AUTOEXP_MODELS. A quarter of every later batch re-runs batch-0 seeds and
# variances (control episodes), so batches are compared on matched tasks:
#   autoexp run experiments/tablesetting-learning.yaml
#   autoexp status --archive runs/tablesetting-learning/archive.db
#   autoexp report --archive runs/tablesetting-learning/archive.db --out report.html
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
  episodes: 78
  jobs: 2
  seed: 20261214
  learning:
    batch-episodes: 26
    control-share: 0.5
    timeout: 1800
