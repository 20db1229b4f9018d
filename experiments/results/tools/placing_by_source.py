#!/usr/bin/env python3
"""Placings at a seat or table by where their first spot came from (placement-source of the
first spot tried: heuristic draw, experience-ranked draw; 'none': no spot was tried), batch 0
against the learned versions. usage: placing_by_source.py ARCHIVE [object types, comma-separated]"""
import collections
import sys

from archive import open_archive, placings, subtree

db = open_archive(sys.argv[1])
types = set(sys.argv[2].split(",")) if len(sys.argv) > 2 else None
counts = collections.Counter()
for group, (_, par, kids), i, success in placings(db, types):
    sources = [s for k in sorted(subtree(kids, i)) for s in par[k]["placement-source"]]
    counts[(group, sources[0] if sources else "none", success)] += 1
print("group     first spot   placed/placings")
for group in ("batch 0", "learned"):
    for source in sorted({s for g, s, _ in counts if g == group}):
        ok, n = counts[(group, source, 1)], counts[(group, source, 1)] + counts[(group, source, 0)]
        print(f"{group:9} {source:12} {ok}/{n} ({ok / n:.2f})")
