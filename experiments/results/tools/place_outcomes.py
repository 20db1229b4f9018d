#!/usr/bin/env python3
"""Why placing fails: per PlacingAnObject context (failed), the failure messages in its subtree
(last one first). usage: place_outcomes.py ARCHIVE [model_version|all]"""
import sys, collections, re
from archive import open_archive, children, subtree
db = open_archive(sys.argv[1])
want = sys.argv[2] if len(sys.argv) > 2 else "all"
ver = {}
for eid, in db.execute("select id from em_episodes"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    ver[eid] = md.get("models", "") or "b0"
final = collections.Counter(); allf = collections.Counter(); n = ok = 0
for eid, v in ver.items():
    if want != "all" and v != want: continue
    ctx = {r[0]: r[1:] for r in db.execute("select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    for i, (p, t, s) in ctx.items():
        if t != "PlacingAnObject": continue
        n += 1; ok += s
        if s: continue
        sub = subtree(kids, i)
        fs = db.execute(f"select failure_class, message, time_sim from em_failures where context_id in ({','.join(map(str,sub))}) order by time_sim, id").fetchall()
        norm = lambda m: re.sub(r"[0-9.\-]+", "#", m)[:110]
        if fs: final[(fs[-1][0], norm(fs[-1][1]))] += 1
        for f in fs: allf[(f[0], norm(f[1]))] += 1
print(f"placings {n}, ok {ok}")
print("final failure:"); [print(c, k) for k, c in final.most_common(12)]
print("all failures inside:"); [print(c, k) for k, c in allf.most_common(12)]
