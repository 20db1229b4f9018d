#!/bin/sh
# A campaign worker that takes a little while (for kill/resume tests).
echo "worker: ready"
sleep "${1:-0.3}"
echo "worker: done"
