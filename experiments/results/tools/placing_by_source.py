#!/usr/bin/env python3
"""Placings at a seat or table by where their first spot came from (placement-source of the
first spot tried: heuristic draw, experience-ranked draw; 'none': no spot was tried), batch 0
against the learned versions. usage: placing_by_source.py ARCHIVE [object types, comma-separated]"""
import collections
import sys

from archive import open_archive, children, subtree

db = open_archive(sys.argv[1])
types = set(sys.argv[2].split(",")) if len(sys.argv) > 2 else None
ver = {}
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    ver[eid] = md.get("models", "") or "b0"
counts = collections.Counter()
for eid, v in ver.items():
    group = "batch 0" if v == "b0" else "learned"
    ctx = {r[0]: r[1:] for r in db.execute(
        "select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    par = collections.defaultdict(lambda: collections.defaultdict(list))
    for cid, name, val in db.execute("select context_id,name,value from em_parameters "
                                     "where episode_id=? order by context_id, seq", (eid,)):
        par[cid][name].append(val)
    for i, (_, task, success) in ctx.items():
        if task != "PlacingAnObject":
            continue
        kind = par[i]["object-type"][0] if par[i]["object-type"] else "?"
        if types and kind not in types:
            continue
        sources = [s for k in sorted(subtree(kids, i)) for s in par[k]["placement-source"]]
        counts[(group, sources[0] if sources else "none", success)] += 1
print("group     first spot   placed/placings")
for group in ("batch 0", "learned"):
    for source in sorted({s for g, s, _ in counts if g == group}):
        ok, n = counts[(group, source, 1)], counts[(group, source, 1)] + counts[(group, source, 0)]
        print(f"{group:9} {source:12} {ok}/{n} ({ok / n:.2f})")
