#!/bin/sh
# Prints the models it was given and completes.
echo "models=$AUTOEXP_MODELS"
echo "worker: done"
