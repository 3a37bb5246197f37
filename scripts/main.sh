#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and render the paper's Figure 2 utterance into
# out/ (until the render command exists: the body demo, out/body-demo.bvh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
mkdir -p out
if ./build/coverbal render --help >/dev/null 2>&1; then
  ./build/coverbal render examples/figure2.xml -o out
else
  ./build/coverbal body-demo -o out
fi
