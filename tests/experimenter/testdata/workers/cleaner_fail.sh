#!/bin/sh
# A cleaner that fails before its checklist completed.
echo "cannot clean" >&2
exit 1
