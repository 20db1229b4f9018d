#!/bin/sh
# The last line has no newline.
printf 'worker: ready\nworker: done'
