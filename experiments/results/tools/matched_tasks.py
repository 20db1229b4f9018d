#!/usr/bin/env python3
"""Matched tasks, counted task by task: for each model version's control episodes (the same
seed and variance as a batch-0 episode), the tasks the learned robot placed and batch 0 did not
("won", by batch 0's failure and where the object lay) and the reverse ("lost", by the learned
robot's failure). learning-curve's "tasks placed" is the mean over episodes of each episode's
share; this pools the tasks, so an 8-task episode weighs four times a 2-task one.
usage: matched_tasks.py ARCHIVE"""
import collections
import json
import sys

from archive import open_archive

db = open_archive(sys.argv[1])
complete = {eid for eid, in db.execute("select id from em_episodes where complete=1")}
meta = collections.defaultdict(dict)
for eid, key, value in db.execute(
    "select episode_id,key,value from em_metadata where key in ('seed','variance','models','tasks','scene')"
):
    if eid in complete:  # a running campaign's open episodes have no outcome yet
        meta[eid][key] = value


def tasks(m):
    return json.loads(m.get("tasks") or "[]") or []


batch0 = {(m["seed"], m["variance"]): eid for eid, m in meta.items() if not m.get("models")}
totals = collections.defaultdict(lambda: [0, 0, 0, 0])  # pairs, tasks, placed b0, placed now
changes = collections.defaultdict(collections.Counter)
for eid, m in meta.items():
    version = m.get("models")
    base = batch0.get((m.get("seed"), m.get("variance")))
    if not version or base is None:
        continue
    where = collections.defaultdict(list)
    for o in json.loads(m["scene"])["objects"]:
        where[o["type"]].append(o["location"] or "none")
    before, now = tasks(meta[base]), tasks(m)
    t = totals[version]
    t[0] += 1
    t[1] += len(before)
    t[2] += sum(x["placed"] for x in before)
    t[3] += sum(y["placed"] for y in now)
    for x, y in zip(before, now):
        places = where[x["object-type"]]
        at = places[0] if len(places) == 1 else "multi"
        if y["placed"] and not x["placed"]:
            changes[version][f"won  (b0: {x['failure']}) @{at}"] += 1
        if x["placed"] and not y["placed"]:
            changes[version][f"lost ({y['failure']}) @{at}"] += 1

for version in sorted(totals):
    pairs, n, b0, now = totals[version]
    won = sum(c for k, c in changes[version].items() if k.startswith("won"))
    print(f"{version}: {pairs} pairs, {n} tasks, placed {b0} ({b0 / n:.2f}) -> {now} "
          f"({now / n:.2f}); won {won}, lost {sum(changes[version].values()) - won}")
    for key, count in changes[version].most_common():
        if count >= 2:
            print(f"    {count:3d}  {key}")
