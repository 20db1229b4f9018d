#!/usr/bin/env python3
"""Cost of FetchAndPlace's other-instance retries: failures and sim time in the 2nd+ fetch of
a FetchAndPlace, split by whether the FetchAndPlace then succeeded. usage: retry_cost.py ARCHIVE"""
import sys, collections
from archive import open_archive, children, subtree
db = open_archive(sys.argv[1])
agg = collections.defaultdict(collections.Counter)
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    v = md.get("models", "") or "b0"
    ctx = {r[0]: r[1:] for r in db.execute("select id,parent_id,task_type,success,start_sim,end_sim from em_contexts where episode_id=?", (eid,))}
    kids = children(ctx)
    nf = collections.Counter(dict(db.execute("select context_id, count(*) from em_failures where episode_id=? group by 1", (eid,))))
    a = agg[v]; a["eps"] += 1
    for i, (p, t, s, t0, t1) in ctx.items():
        if t != "FetchAndPlace": continue
        fetches = sorted((j for j in subtree(kids, i) if ctx[j][1] == "FetchingAnObject"), key=lambda j: ctx[j][3])
        for j in fetches[1:]:
            k = "ok" if s else "fail"
            a[k + "n"] += 1; a[k + "f"] += sum(nf[x] for x in subtree(kids, j)); a[k + "t"] += (ctx[j][4] or ctx[j][3]) - ctx[j][3]
for v in sorted(agg):
    a = agg[v]; e = a["eps"]
    print(f"{v:4} retried fetches/ep: then placed {a['okn']/e:.2f} (f/ep {a['okf']/e:.1f}, t/ep {a['okt']/e:.0f}) | task failed anyway {a['failn']/e:.2f} (f/ep {a['failf']/e:.1f}, t/ep {a['failt']/e:.0f})")
