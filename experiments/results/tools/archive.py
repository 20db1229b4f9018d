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
