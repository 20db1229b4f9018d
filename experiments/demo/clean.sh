#!/usr/bin/env bash
# Demo cleaner: removes scratch files a worker might have left and says so.
rm -f "${AUTOEXP_EPISODE_DIR:-/nonexistent}"/scratch.* 2>/dev/null
echo "cleanup done"
