#!/usr/bin/env python3
"""Pick-up success by the robot's distance from the object (5 cm bins) per model version, for
object types at one location: where standing matters. usage: picks_by_stand.py ARCHIVE
LOCATION TYPE[,TYPE...]"""
import sys, collections
from archive import open_archive

db = open_archive(sys.argv[1])
location, types = sys.argv[2], sys.argv[3].split(",")
query = f"""select c.success, d.value,
  coalesce((select value from em_metadata m where m.episode_id=c.episode_id and m.key='models'), '')
 from em_contexts c
 join em_parameters t on t.episode_id=c.episode_id and t.context_id=c.id and t.name='object-type'
 join em_parameters l on l.episode_id=c.episode_id and l.context_id=c.id and l.name='location'
 join em_parameters d on d.episode_id=c.episode_id and d.context_id=c.id
                      and d.name='robot-object-distance'
 where c.task_type='PickingUpAnObject' and t.value in ({','.join('?' * len(types))})
   and l.value=?"""
bins = collections.defaultdict(lambda: [0, 0])
for success, distance, version in db.execute(query, types + [location]):
    key = (version or "b0", round(float(distance) * 20) / 20)
    bins[key][0] += 1
    bins[key][1] += success == 1
print("version  distance m  picks  succeeded")
for (version, distance), (n, ok) in sorted(bins.items()):
    print(f"{version:8s} {distance:10.2f} {n:6d} {ok:6d} {ok / n:.2f}")
