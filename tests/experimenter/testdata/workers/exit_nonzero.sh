#!/bin/sh
# Exits with an error before its checklist completed.
echo "worker: ready"
echo "worker: cannot open display" >&2
exit 3
