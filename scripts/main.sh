#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: set up, build, and render the paper's Figure 2 utterance into
# out/ (speech.wav, animation.bvh, animation.glb, timeline.json, timeline.svg and the viewer).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/coverbal render examples/figure2.xml -o out
