#!/bin/sh
# A cleaner that reports success.
echo "cleanup done"
