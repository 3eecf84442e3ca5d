#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time on a fresh copy of its seed corpus (the seeds
# in the source tree are never written to). Usage: run-fuzzer.sh FUZZER SEEDS WORK SECONDS
# A finding fails with the reproducer's path under WORK/artifacts/ and the command to
# replay it.
set -uo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4
name=$(basename "$fuzzer")
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"
# -timeout: one input running over 10 s is a hang; -malloc_limit_mb: one allocation over
# 512 MB from an input of a few KB is a runaway count; -rss_limit_mb bounds the process.
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus"
status=$?
echo "$name: corpus $(ls "$work/corpus" | wc -l) files after the run (seeds: $(ls "$seeds" | wc -l))"
if [ $status -ne 0 ]; then
  for artifact in "$work"/artifacts/*; do
    [ -e "$artifact" ] || continue
    echo "$name: FAILED, reproducer: $artifact"
    echo "$name: replay with: $fuzzer $artifact"
  done
fi
exit $status
