#!/usr/bin/env bash
# Installs every build, test and benchmark dependency of coverbal from Debian's packages, then the web
# viewer's npm packages (scripts/setup-web.sh). Idempotent: what is installed is skipped; nothing is
# downloaded from anywhere but Debian's archive and the npm registry.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  clang libclang-rt-14-dev clang-format clang-tidy
  libeigen3-dev libpugixml-dev libespeak-ng-dev espeak-ng-data
  nlohmann-json3-dev libcli11-dev libtinygltf-dev
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
  libboost-dev python3-websockets
  nodejs chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# npm ships with NodeSource's nodejs; Debian's own nodejs needs Debian's npm beside it.
if ! command -v npm >/dev/null 2>&1; then
  missing+=(npm)
fi

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all Debian packages present" >&2
fi

# The browser tests' playwright-core needs Node.js 20 or newer (Debian 12's own nodejs is 18; the machines
# coverbal is built on carry 20): said now, not only when the browser tests fail.
node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$node_major" -lt 20 ]; then
  echo "setup: warning: Node.js $(node --version 2>/dev/null || echo missing) found; the viewer builds," \
    "but its browser tests (playwright-core) need Node.js 20 or newer" >&2
fi

bash scripts/setup-web.sh
