#!/bin/sh
# Prints its environment contract and its last argument.
for v in AUTOEXP_CAMPAIGN AUTOEXP_EPISODE AUTOEXP_SEED AUTOEXP_VARIANCE AUTOEXP_EPISODE_DIR AUTOEXP_MODELS; do
  eval "echo $v=\${$v-unset}"
done
for last; do :; done
echo "last-arg=$last"
echo "cwd=$(pwd)"
echo "worker: done"
