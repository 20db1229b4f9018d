#!/bin/sh
# stdout and stderr interleaved; each stream carries one checklist item.
i=0
while [ $i -lt 2000 ]; do
  echo "out line $i"
  echo "err line $i" >&2
  i=$((i + 1))
done
echo "worker: ready" >&2
echo "worker: done"
