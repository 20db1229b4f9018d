#!/usr/bin/env bash
# A small real worker for the demo campaign until the table-setting worker exists: it reads
# the task variance like a real worker, "works" for a moment and reports like one.
set -u
variance="${1:-{\}}"
echo "fake-robot: world ready (episode ${AUTOEXP_EPISODE:-?}, seed ${AUTOEXP_SEED:-?})"
echo "fake-robot: variance $variance"
echo "fake-robot: running"
sleep 0.2
# Every fifth episode "loses" its connection: exercises the quit hook path.
if (( ${AUTOEXP_EPISODE:-0} % 5 == 3 )); then
  echo "fake-robot: ERROR lost connection to simulator" >&2
  sleep 5
fi
echo "fake-robot: done success"
