#!/usr/bin/env bash
# Configures a build folder when it is not configured yet, or was configured with another COVERBAL_WERROR:
#   scripts/configure.sh DIR [cmake -D options ...]
# COVERBAL_WERROR (environment; ON or OFF, default OFF) is passed to CMake: ON makes compiler warnings
# errors (.ci/run sets it). A configured folder with the same value is left alone (the build re-runs CMake
# when a CMakeLists changes).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: $0 DIR [cmake options ...]" >&2; exit 2; }
dir="$1"
shift
case "${COVERBAL_WERROR:-OFF}" in
  ON | on | 1 | TRUE | true | YES | yes) werror=ON ;;
  OFF | off | 0 | FALSE | false | NO | no | '') werror=OFF ;;
  *) echo "$0: COVERBAL_WERROR must be ON or OFF, not '$COVERBAL_WERROR'" >&2; exit 2 ;;
esac
configured=""
if [ -f "$dir/build.ninja" ] && [ -f "$dir/CMakeCache.txt" ]; then
  configured=$(sed -n 's/^COVERBAL_WERROR:BOOL=//p' "$dir/CMakeCache.txt")
fi
if [ "$configured" != "$werror" ]; then
  cmake -S . -B "$dir" -G Ninja -DCOVERBAL_WERROR="$werror" "$@"
fi
