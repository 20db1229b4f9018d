#!/bin/sh
# Becomes ready but never finishes.
echo "worker: ready"
exec sleep 30
