#!/usr/bin/env python3
"""Why fetches fail: per FetchingAnObject context, its outcome, the object's location and the
message of the failure that ended it. usage: fetch_outcomes.py ARCHIVE [model_version|all]"""
import sys, collections, re
from archive import open_archive, children, subtree
db = open_archive(sys.argv[1])
want = sys.argv[2] if len(sys.argv) > 2 else "all"
eps = {}
for eid, in db.execute("select id from em_episodes"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    eps[eid] = md
def version(md): return md.get("models", md.get("model-version", "?"))
tally = collections.Counter(); loc_tally = collections.Counter(); n = 0; ok = 0
per_loc = collections.defaultdict(lambda: [0, 0])
for eid, md in eps.items():
    if want != "all" and version(md) != want: continue
    ctx = {r[0]: r[1:] for r in db.execute(
        "select id,parent_id,task_type,success,failure_class from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    params = collections.defaultdict(dict)
    for cid, name, value in db.execute(
            "select context_id,name,value from em_parameters where episode_id=?", (eid,)):
        params[cid].setdefault(name, value)
    fails = collections.defaultdict(list)
    for cid, fid, fc, msg in db.execute(
            "select context_id,id,failure_class,message from em_failures where episode_id=? order by id", (eid,)):
        fails[cid].append((fid, fc, msg))
    for i, (p, tt, succ, fc) in ctx.items():
        if tt != "FetchingAnObject": continue
        n += 1
        sub = subtree(kids, i)
        loc = params[i].get("location")
        if loc is None:
            for j in sub:
                if ctx[j][1] == "PickingUpAnObject" and "location" in params[j]:
                    loc = params[j]["location"]; break
        navs = sum(1 for j in sub if ctx[j][1] == "PickingUpAnObject")
        per_loc[loc][0] += 1
        if succ == 1:
            ok += 1; per_loc[loc][1] += 1; continue
        last = None
        for j in sub:
            for f in fails[j]:
                if last is None or f[0] > last[0]: last = f
        msg = last[2] if last else "?"
        msg = re.sub(r"[-0-9.]+", "#", msg)[:90]
        tally[(fc, "picks>0" if navs else "nopick", msg)] += 1
print(f"fetches {n}, succeeded {ok}")
for k, v in tally.most_common(25): print(v, k)
print("by location (fetches, ok):")
for k, v in sorted(per_loc.items(), key=lambda kv: -kv[1][0]): print(" ", k, v)
