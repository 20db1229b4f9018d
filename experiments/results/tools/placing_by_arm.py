#!/usr/bin/env python3
"""Placings by the arm that holds the object and the grasp type of the last successful pick
before it, batch 0 against the learned versions: how many had no spot to try ('no spot': the
placing failed before any spot) and how many ended placed.
usage: placing_by_arm.py ARCHIVE [object types, comma-separated]"""
import collections
import sys

from archive import open_archive, children, subtree

db = open_archive(sys.argv[1])
types = set(sys.argv[2].split(",")) if len(sys.argv) > 2 else None
ver = {}
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    ver[eid] = md.get("models", "") or "b0"
counts = collections.Counter()  # (group, arm/grasp, spot tried, placed)
for eid, v in ver.items():
    group = "batch 0" if v == "b0" else "learned"
    ctx = {r[0]: r[1:] for r in db.execute(
        "select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    par = collections.defaultdict(lambda: collections.defaultdict(list))
    for cid, name, val in db.execute("select context_id,name,value from em_parameters "
                                     "where episode_id=? order by context_id, seq", (eid,)):
        par[cid][name].append(val)
    picks = sorted(i for i, (_, task, ok) in ctx.items() if task == "PickingUpAnObject" and ok)
    for i, (_, task, success) in ctx.items():
        if task != "PlacingAnObject":
            continue
        kind = par[i]["object-type"][0] if par[i]["object-type"] else "?"
        if types and kind not in types:
            continue
        tried = any(par[k]["placement-source"] for k in subtree(kids, i))
        before = [p for p in picks if p < i]  # contexts are numbered in the order they began
        grasp = par[before[-1]]["grasp-type"][0] if before and par[before[-1]]["grasp-type"] else "?"
        arm = par[i]["arm"][0] if par[i]["arm"] else "?"
        counts[(group, f"{arm}/{grasp}", tried, success)] += 1
print("group    arm/grasp     placings  no spot        placed")
for group, how in sorted({k[:2] for k in counts}):
    n = sum(c for k, c in counts.items() if k[:2] == (group, how))
    none = sum(c for k, c in counts.items() if k[:3] == (group, how, False))
    ok = sum(c for k, c in counts.items() if k[:2] == (group, how) and k[3] == 1)
    print(f"{group:8} {how:13} {n:8d}  {none:4d} ({none / n:.2f})  {ok:4d} ({ok / n:.2f})")
