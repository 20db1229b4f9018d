"""Read-only access to an autoexp archive's em_* tables, shared by the tools here."""
import collections
import sqlite3


def open_archive(path):
    """The archive at `path`, opened read-only (a running campaign may be writing it)."""
    return sqlite3.connect(f"file:{path}?mode=ro", uri=True)


def children(ctx):
    """{parent id: [child ids]} of {context id: (parent id, ...)}."""
    kids = collections.defaultdict(list)
    for i, row in ctx.items():
        kids[row[0]].append(i)
    return kids


def subtree(kids, i):
    """Context `i` and everything below it."""
    out, stack = [i], [i]
    while stack:
        for k in kids[stack.pop()]:
            out.append(k)
            stack.append(k)
    return out


def model_versions(db):
    """{episode id: model version ('b0' for batch 0)} of the complete episodes."""
    out = {}
    for eid, in db.execute("select id from em_episodes where complete=1"):
        row = db.execute("select value from em_metadata where episode_id=? and key='models'",
                         (eid,)).fetchone()
        out[eid] = (row[0] if row else "") or "b0"
    return out


def episode_tree(db, eid):
    """An episode's contexts {id: (parent id, task type, success)} and their parameters
    {context id: {name: [values in recorded order]}}."""
    ctx = {r[0]: r[1:] for r in db.execute(
        "select id,parent_id,task_type,success from em_contexts where episode_id=?", (eid,))}
    par = collections.defaultdict(lambda: collections.defaultdict(list))
    for cid, name, val in db.execute("select context_id,name,value from em_parameters "
                                     "where episode_id=? order by context_id, seq", (eid,)):
        par[cid][name].append(val)
    return ctx, par


def placings(db, types=None):
    """Each PlacingAnObject context of the complete episodes, of the object `types` when given:
    (group 'batch 0' or 'learned', its episode's (contexts, parameters, children), context id,
    success)."""
    for eid, version in model_versions(db).items():
        ctx, par = episode_tree(db, eid)
        tree = (ctx, par, children(ctx))
        for i, (_, task, success) in ctx.items():
            kind = par[i]["object-type"][0] if par[i]["object-type"] else "?"
            if task == "PlacingAnObject" and (not types or kind in types):
                yield ("batch 0" if version == "b0" else "learned"), tree, i, success
