#!/bin/sh
# Ignores SIGTERM: the supervisor must use SIGKILL after the grace period.
trap '' TERM
echo "worker: ready"
echo "worker: done"
while true; do sleep 1; done
