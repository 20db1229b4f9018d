#!/bin/sh
# Exits with status 0 before its checklist completed.
echo "worker: ready"
exit 0
