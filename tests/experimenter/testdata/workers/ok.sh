#!/bin/sh
# Completes its checklist and exits.
echo "worker: ready"
echo "worker: done"
