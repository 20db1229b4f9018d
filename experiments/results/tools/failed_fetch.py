#!/usr/bin/env python3
"""Inside failed fetches: found or not, failures by class and task type, per version.
usage: failed_fetch.py ARCHIVE [versions]"""
import sys, collections, re
from archive import open_archive, children, subtree
db = open_archive(sys.argv[1])
ver = {}
for eid, in db.execute("select id from em_episodes where complete=1"):
    md = dict(db.execute("select key,value from em_metadata where episode_id=?", (eid,)))
    ver[eid] = md.get("models", "") or "b0"
want = sys.argv[2:] or sorted(set(ver.values()))
for v in want:
    ids = [e for e, x in ver.items() if x == v]
    kinds = collections.Counter(); fails = collections.Counter(); where = collections.Counter()
    for eid in ids:
        ctx = {r[0]: r[1:] for r in db.execute("select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
        kids = children(ctx)
        loc = dict(db.execute("select context_id, value from em_parameters where episode_id=? and name='location'", (eid,)))
        for i, (p, t, s) in ctx.items():
            if t != "FetchingAnObject" or s: continue
            sub = subtree(kids, i)
            found = i in loc
            picks = sum(1 for j in sub if ctx[j][1] == "PickingUpAnObject")
            kind = "not found" if not found else ("found, no pick" if not picks else "found, picks failed")
            kinds[kind] += 1
            for cls, tt, msg in db.execute(f"select f.failure_class, c.task_type, f.message from em_failures f join em_contexts c on c.id=f.context_id and c.episode_id=f.episode_id where f.episode_id={eid} and f.context_id in ({','.join(map(str,sub))})"):
                fails[(kind, cls)] += 1
                if kind == "not found": where[re.sub(r"[0-9.\-]+", "#", msg)[:80]] += 1
    n = len(ids)
    print(v, n, {k: round(c / n, 2) for k, c in kinds.items()})
    for k, c in sorted(fails.items(), key=lambda kv: -kv[1])[:12]: print(f"   {c/n:5.1f}", k)
    print("  not found, top messages:")
    for k, c in where.most_common(8): print(f"   {c/n:5.1f}", k)
