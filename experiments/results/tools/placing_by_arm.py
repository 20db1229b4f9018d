#!/usr/bin/env python3
"""Placings by the arm that holds the object and the grasp type of the last successful pick
before it, batch 0 against the learned versions: how many had no spot to try ('no spot': the
placing failed before any spot) and how many ended placed.
usage: placing_by_arm.py ARCHIVE [object types, comma-separated]"""
import collections
import sys

from archive import open_archive, placings, subtree

db = open_archive(sys.argv[1])
types = set(sys.argv[2].split(",")) if len(sys.argv) > 2 else None
counts = collections.Counter()  # (group, arm/grasp, spot tried, placed)
for group, (ctx, par, kids), i, success in placings(db, types):
    # the last successful pick before the placing (contexts are numbered as they began)
    picks = [p for p, (_, task, ok) in ctx.items() if task == "PickingUpAnObject" and ok and p < i]
    pick = max(picks) if picks else None
    grasp = par[pick]["grasp-type"][0] if pick is not None and par[pick]["grasp-type"] else "?"
    arm = par[i]["arm"][0] if par[i]["arm"] else "?"
    tried = any(par[k]["placement-source"] for k in subtree(kids, i))
    counts[(group, f"{arm}/{grasp}", tried, success)] += 1
print("group    arm/grasp     placings  no spot        placed")
for group, how in sorted({k[:2] for k in counts}):
    n = sum(c for k, c in counts.items() if k[:2] == (group, how))
    none = sum(c for k, c in counts.items() if k[:3] == (group, how, False))
    ok = sum(c for k, c in counts.items() if k[:2] == (group, how) and k[3] == 1)
    print(f"{group:8} {how:13} {n:8d}  {none:4d} ({none / n:.2f})  {ok:4d} ({ok / n:.2f})")
