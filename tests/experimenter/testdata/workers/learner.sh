#!/bin/sh
# A stand-in learner for the schedule tests: `learner.sh --out DIR --until N [--fail]`
# writes DIR/manifest.json naming the episodes it would learn from.
out= until= fail=
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift ;;
    --until) until=$2; shift ;;
    --fail) fail=1 ;;
  esac
  shift
done
echo "learning from episodes < $until into $out"
[ -n "$fail" ] && { echo "learner: cannot build models" >&2; exit 1; }
mkdir -p "$out"
printf '{"version": "test", "source_episodes": %s}\n' "$until" > "$out/manifest.json"
