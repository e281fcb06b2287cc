#!/usr/bin/env bash
# run_fuzzer.sh FUZZER SEEDS WORK SECONDS: fuzz for SECONDS from the committed
# SEEDS in a scratch copy WORK; prints libFuzzer's final statistics (executions,
# corpus) and fails on the first crash, leak of time (-timeout) or memory.
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"
# One input may take at most 10 s and 2 GiB; -print_final_stats for the execution count.
exec "$fuzzer" "$work/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$work/artifacts/" -print_final_stats=1 -seed=1
