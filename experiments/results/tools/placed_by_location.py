#!/usr/bin/env python3
"""Tasks placed by where the task's object lay at the start (its only instance's location, or
'multi' when the scene has several) and by object type, for batch 0 and the learned versions.
usage: placed_by_location.py ARCHIVE"""
import sys, collections, json
from archive import open_archive

db = open_archive(sys.argv[1])
groups = ["b0", "v1-2", "v3-5"]
tab = collections.defaultdict(lambda: [0, 0])
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    v = md.get("models", "") or "b0"
    group = "b0" if v == "b0" else ("v1-2" if v in ("v1", "v2") else "v3-5")
    where = collections.defaultdict(list)
    for o in json.loads(md["scene"])["objects"]:
        where[o["type"]].append(o["location"] or "none")
    for t in json.loads(md.get("tasks") or "[]") or []:
        locs = where.get(t["object-type"], [])
        loc = locs[0] if len(locs) == 1 else ("multi" if locs else "absent")
        for key in (loc, "ALL", "type:" + t["object-type"]):
            tab[(key, group)][0] += 1
            tab[(key, group)][1] += bool(t["placed"])
print(f"{'where / type':24s}" + "".join(f"{g:>18s}" for g in groups))
for key in sorted(set(k for k, _ in tab)):
    cells = []
    for g in groups:
        n, ok = tab[(key, g)]
        cells.append(f"{ok:5d}/{n:4d} {ok / n:.2f}" if n else f"{'-':>14s}")
    print(f"{key:24s}" + "".join(f"{c:>18s}" for c in cells))
