#!/bin/sh
# 10 MB of output in one burst before the last checklist line.
echo "worker: ready"
head -c 10000000 /dev/zero | tr '\0' 'x' | fold -w 99
echo "worker: done"
