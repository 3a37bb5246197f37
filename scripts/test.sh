#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: set up, build, run all tests (unit, end-to-end, browser), install
# the library and build examples/embed against it, then the unit tests again under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/), and the MURML fuzzer for a bounded time. Exit status 0 only when
# everything passed. COVERBAL_WERROR=ON (as .ci/run sets it) makes compiler warnings errors in every build.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/setup.sh
bash scripts/build.sh
# --no-tests=error: a build without tests (or a broken label) fails instead of passing with nothing run.
(cd build && ctest --output-on-failure --no-tests=error -j "$jobs")
# The benchmarks must run (their numbers are not judged here; see docs/benchmarks.md).
./build/bench/coverbal-bench --benchmark_min_time=0.001 >/dev/null

# The library as another project uses it: installed into a fresh prefix, found by CMake and by pkg-config.
bash scripts/install-test.sh build

# Sanitizers: the unit tests again, in a second build folder.
bash scripts/configure.sh build-asan -DCMAKE_BUILD_TYPE=Debug -DCOVERBAL_SANITIZE=ON -DCOVERBAL_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-O1"
cmake --build build-asan
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure --no-tests=error -j "$jobs" -L unit)

bash scripts/fuzz.sh "${COVERBAL_FUZZ_SECONDS:-60}"
echo "coverbal: all tests passed"
