#!/usr/bin/env python3
"""Per model version (and control flag): episodes, task success shares, pick-up success,
failures per episode by class. usage: stats.py ARCHIVE"""
import sys, collections, json
from archive import open_archive
db = open_archive(sys.argv[1])
eps = collections.defaultdict(list)
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    eps[md.get("models", "") or "b0"].append(eid)
def q(sql, ids):
    return db.execute(sql.replace("IDS", ",".join(map(str, ids)))).fetchall()
classes = [r[0] for r in db.execute("select failure_class from em_failures group by 1 order by count(*) desc limit 8")]
print("version n  " + " ".join(f"{t[:10]:>11}" for t in ["FetchPlace", "Fetching", "PickingUp", "Placing"]) + "  fail/ep " + " ".join(c[:12] for c in classes))
for v in sorted(eps, key=lambda k: (k != "b0", k)):
    ids = eps[v]
    row = []
    for t in ["FetchAndPlace", "FetchingAnObject", "PickingUpAnObject", "PlacingAnObject"]:
        ok, n = q(f"select coalesce(sum(success),0), count(*) from em_contexts where episode_id in (IDS) and task_type='{t}'", ids)[0]
        row.append(f"{ok:>4}/{n:<4}{(ok/n if n else 0):.2f}")
    f = dict(q("select failure_class, count(*) from em_failures where episode_id in (IDS) group by 1", ids))
    tot = sum(f.values()) / len(ids)
    print(f"{v:7} {len(ids):<3}" + " ".join(f"{r:>11}" for r in row) + f"  {tot:6.1f} " + " ".join(f"{f.get(c,0)/len(ids):12.1f}" for c in classes))
