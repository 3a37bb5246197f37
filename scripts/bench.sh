#!/usr/bin/env bash
# Builds and runs every benchmark of coverbal-bench (Google Benchmark), five repetitions each, and keeps the
# raw results in build/benchmark-results.json. docs/benchmarks.md says how to get stable numbers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh coverbal-bench
./build/bench/coverbal-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out=build/benchmark-results.json --benchmark_out_format=json "$@"
