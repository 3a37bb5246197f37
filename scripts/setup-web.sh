#!/usr/bin/env bash
# Installs the browser viewer's npm packages (web/package-lock.json, `npm ci`) and builds the viewer into
# web/dist. Called at the end of scripts/setup.sh. Idempotent: quick when both are up to date. Downloads no
# browser (the tests use Debian's /usr/bin/chromium).
set -euo pipefail
cd "$(dirname "$0")/../web"

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "setup-web: node and npm are needed (Debian nodejs; see scripts/setup.sh)" >&2
  exit 3
fi

# npm ci when node_modules is missing or older than the lock file.
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup-web: npm ci" >&2
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
  touch node_modules/.package-lock.json
else
  echo "setup-web: npm packages present" >&2
fi

# Rebuild dist/ when a source is newer than it.
if [ ! -f dist/viewer.js ] || [ -n "$(find index.html build.mjs src package-lock.json -newer dist/viewer.js -print -quit)" ]; then
  echo "setup-web: building the viewer into web/dist" >&2
  node build.mjs dist
else
  echo "setup-web: web/dist is up to date" >&2
fi
