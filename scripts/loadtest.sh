#!/usr/bin/env bash
# The load test of coverbal serve (scripts/loadtest.py): builds coverbal (Release) and runs the two loads of
# docs/benchmarks.md — 200 agents gesturing for 60 s, and 20 agents speaking and gesturing for 30 s.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure.sh build-release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-release --target coverbal_cli >/dev/null
/usr/bin/python3 scripts/loadtest.py --coverbal build-release/coverbal --agents "${AGENTS:-200}" --seconds "${SECONDS_:-60}"
/usr/bin/python3 scripts/loadtest.py --coverbal build-release/coverbal --agents "${SPEAKERS:-20}" --seconds 30 --speech
