#!/usr/bin/env bash
# The installed library as another project sees it: installs BUILD (default build/, already built) into a
# fresh prefix BUILD/install-test/prefix, checks what was installed, then builds examples/embed against it
# twice, with CMake (find_package through CMAKE_PREFIX_PATH) and with pkg-config, and runs both programs.
#   scripts/install-test.sh [BUILD]
# Exits non-zero when any step fails.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="$build/install-test"
prefix="$work/prefix"
rm -rf "$work"
mkdir -p "$work"

echo "== installing into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

fail() {
  echo "install-test: $*" >&2
  exit 1
}
# A consumer sees coverbal's headers only: nothing beside include/coverbal/, and no path of the source or
# build tree in the installed CMake and pkg-config files.
[ -f "$prefix/include/coverbal/engine.h" ] || fail "include/coverbal/engine.h was not installed"
stray=$(find "$prefix/include" -mindepth 1 -not -path "$prefix/include/coverbal" -not -path "$prefix/include/coverbal/*")
[ -z "$stray" ] || fail "installed outside include/coverbal/: $stray"
mapfile -t interface < <(find "$prefix" -path "$prefix/lib*/cmake/coverbal/*" -type f -o -name coverbal.pc)
[ ${#interface[@]} -ge 4 ] || fail "the CMake package files or coverbal.pc were not installed"
for tree in "$root" "$build"; do
  if grep -l -F "$tree" "${interface[@]}"; then fail "the installed interface names $tree (files above)"; fi
done
[ -f "$prefix/share/coverbal/data/skeleton.json" ] || fail "share/coverbal/data/ was not installed"

echo "== examples/embed with find_package(coverbal)"
cmake -S "$root/examples/embed" -B "$work/embed" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/embed-configure.log" || { cat "$work/embed-configure.log" >&2; exit 1; }
cmake --build "$work/embed"
"$work/embed/embed"

echo "== examples/embed with pkg-config"
PKG_CONFIG_PATH="$(dirname "$(find "$prefix" -name coverbal.pc)")"
export PKG_CONFIG_PATH
# --static: libcoverbal.a brings what it links (espeak-ng, pugixml, threads) only through the private fields.
# The rpath finds a shared libcoverbal (-DBUILD_SHARED_LIBS=ON) in the prefix.
# shellcheck disable=SC2046  # pkg-config's output is meant to be split into arguments
g++ -std=c++20 -O2 "$root/examples/embed/embed.cpp" -o "$work/embed-pkg-config" \
  $(pkg-config --static --cflags --libs coverbal) -Wl,-rpath,"$(pkg-config --variable=libdir coverbal)"
"$work/embed-pkg-config"
echo "== the installed library works"
