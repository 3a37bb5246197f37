#!/usr/bin/env bash
# Configures and builds coverbal into build/ (RelWithDebInfo: optimized, with debug info). Extra arguments
# go to the build (e.g. a target name). Quick when nothing changed. COVERBAL_WERROR=ON makes warnings
# errors (scripts/configure.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/configure.sh build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build "$@"
