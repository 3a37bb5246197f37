#!/usr/bin/env bash
# Configures and builds coverbal into build/ (RelWithDebInfo: optimized, with debug info). Extra arguments
# go to the build (e.g. a target name). Quick when nothing changed.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build build "$@"
