#!/bin/sh
# Dies by a signal before its checklist completed.
echo "worker: ready"
kill -SEGV $$
