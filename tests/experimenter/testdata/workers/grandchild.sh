#!/bin/sh
# Leaves a grandchild running (holding the output pipe) and exits.
sleep 1000 &
echo $! > "$AUTOEXP_EPISODE_DIR/grandchild.pid"
echo "worker: ready"
echo "worker: done"
