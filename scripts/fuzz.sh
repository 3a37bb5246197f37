#!/usr/bin/env bash
# Fuzzes the MURML reader and resolver: builds fuzz/fuzz_murml with clang, libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz, replays tests/murml/fuzz_regressions, then fuzzes for a bounded
# time seeded with the shared corpus.
#   scripts/fuzz.sh [SECONDS]    (default 60)
# Exits non-zero when an input crashes, hangs (10 s) or exceeds 2 GB; the input is left in
# build-fuzz/artifacts/ (turn it into a regression: copy it to tests/murml/fuzz_regressions/).
set -euo pipefail

seconds="${1:-60}"
case "$seconds" in
  '' | *[!0-9]*) echo "usage: $0 [SECONDS]" >&2; exit 2 ;;
esac
root="$(cd "$(dirname "$0")/.." && pwd)"
shared="${COVERBAL_SHARED_DIR:-$(cd "$root/.." && pwd)/shared}"
build="${COVERBAL_FUZZ_BUILD:-$root/build-fuzz}"
for tool in clang clang++ cmake ninja; do
  command -v "$tool" > /dev/null || { echo "$0: $tool is missing (scripts/setup.sh installs it)" >&2; exit 3; }
done

mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCOVERBAL_FUZZ=ON -DCOVERBAL_SANITIZE=ON -DCOVERBAL_TESTS=OFF -DCOVERBAL_BENCH=OFF \
  -DCOVERBAL_WERROR="${COVERBAL_WERROR:-OFF}" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" -DCOVERBAL_SHARED_DIR="$shared" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 3; }
cmake --build "$build" --target fuzz_murml
fuzzer="$build/fuzz/fuzz_murml"

mkdir -p "$build/corpus" "$build/artifacts"
seeds=()
for dir in "$shared/corpus/asap-murml/examples" "$shared/corpus/asap-murml/gestures" \
           "$shared/corpus/bml-realizer-tester/testcases/bml-1/murml" "$root/tests/murml/data" \
           "$root/tests/murml/fuzz_regressions"; do
  [ -d "$dir" ] && seeds+=("$dir")
done
[ ${#seeds[@]} -gt 0 ] || { echo "$0: no seed corpus found under $shared" >&2; exit 3; }

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
common=(-timeout=10 -rss_limit_mb=2048 -max_len=65536 -dict="$root/fuzz/murml.dict"
        -artifact_prefix="$build/artifacts/" -print_final_stats=1)

echo "== replaying the regression inputs and seeds"
"$fuzzer" "${common[@]}" -runs=0 "${seeds[@]}"
echo "== fuzzing for ${seconds} s"
"$fuzzer" "${common[@]}" -max_total_time="$seconds" "$build/corpus" "${seeds[@]}"
echo "== no crash in ${seconds} s"
