#!/bin/sh
# Binary garbage on stdout, then a normal line.
echo "worker: ready"
head -c 200000 /dev/urandom
echo
echo "worker: done"
