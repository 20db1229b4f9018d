#!/bin/sh
# Completes its checklist, then keeps running and prints a fatal line later.
echo "worker: ready"
echo "worker: done"
sleep 0.3
echo "FATAL: simulator died"
sleep 30
