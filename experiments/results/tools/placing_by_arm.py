#!/usr/bin/env python3
"""Placings by the arm that holds the object and the grasp type of the last successful pick
before it, batch 0 against the learned versions: how many had no spot to try ('no spot': the
placing failed before any spot) and how many ended placed.
usage: placing_by_arm.py ARCHIVE [object types, comma-separated]"""
import collections
import sys

from archive import children, episode_tree, model_versions, open_archive, subtree

db = open_archive(sys.argv[1])
types = set(sys.argv[2].split(",")) if len(sys.argv) > 2 else None
ver = model_versions(db)
counts = collections.Counter()  # (group, arm/grasp, spot tried, placed)
for eid, v in ver.items():
    group = "batch 0" if v == "b0" else "learned"
    ctx, par = episode_tree(db, eid)
    kids = children(ctx)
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
