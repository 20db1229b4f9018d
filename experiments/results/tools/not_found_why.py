#!/usr/bin/env python3
"""Fetches that never found their object: the last failures of the InspectingLocation at the
object's true location. usage: not_found_why.py ARCHIVE VERSION"""
import sys, collections, json, re
from archive import open_archive, children, subtree
db = open_archive(sys.argv[1])
want = sys.argv[2]
c = collections.Counter(); never = collections.Counter()
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    if (md.get("models","") or "b0") != want: continue
    scene = json.loads(md["scene"])
    ctx = {r[0]: r[1:] for r in db.execute("select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    par = collections.defaultdict(dict)
    for cid, name, val in db.execute("select context_id,name,value from em_parameters where episode_id=?", (eid,)):
        par[cid].setdefault(name, val)
    for i, (p, t, s) in ctx.items():
        if t != "FetchingAnObject" or s or "location" in par[i]: continue
        typ = par[i].get("object-type")
        truth = {o["location"] for o in scene["objects"] if o["type"] == typ}
        looked = False
        for j in subtree(kids, i):
            if ctx[j][1] == "InspectingLocation" and par[j].get("location") in truth:
                looked = True
                fs = db.execute(f"select failure_class, message from em_failures where episode_id={eid} and context_id in ({','.join(map(str,subtree(kids, j)))}) order by id").fetchall()
                key = re.sub(r"[0-9.\-]+", "#", fs[-1][1])[:90] if fs else "(no failure)"
                c[key] += 1
        if not looked: never[tuple(sorted(truth))] += 1
for k, n in c.most_common(12): print(n, k)
print("true location never inspected:", sum(never.values()), never.most_common(5))
