#!/usr/bin/env bash
# Builds slasim's libFuzzer targets (fuzz/) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in a build folder of their own, and runs each for SECONDS on a
# copy of its seed corpus (fuzz/corpus/<target>/ plus the current examples/ or targets/): the
# three input readers and slasim serve's HTTP parser and handlers (fuzz_serve_http).
# Exits non-zero on any crash, leak, timeout or out-of-memory, naming the reproducer.
#
#   bash scripts/fuzz.sh [SECONDS] [BUILD_DIR]     default: 30 s each, build-fuzz
#
# Installs nothing: clang and libclang-rt-14-dev come from scripts/install-deps.sh.
# Reproduce a finding: BUILD_DIR/fuzz/<target> <reproducer file>
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-30}
build=${2:-build-fuzz}
case "$seconds" in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, not '$seconds'" >&2; exit 2 ;; esac
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (bash scripts/install-deps.sh)" >&2; exit 2; }

sanitize="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
  -DSLASIM_BUILD_TESTS=OFF -DSLASIM_BUILD_BENCH=OFF -DSLASIM_BUILD_FUZZERS=ON -DSLASIM_PYTHON=OFF >/dev/null
cmake --build "$build" --target fuzzers -j2
echo "fuzz.sh: built in $(($(date +%s) - start)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export SLASIM_SOURCE_DIR="$root"

# fuzzer name, then the shipped files that seed it besides fuzz/corpus/<name>/
seeds_of() {
  case "$1" in
    fuzz_design_reader) ls examples/*.json ;;
    fuzz_targets_reader) ls targets/*.json ;;
    fuzz_study_inputs | fuzz_serve_http) ;;
  esac
}

# fuzzer name: its dictionary (the HTTP fuzzer's requests carry JSON bodies: both sets of tokens)
dict_of() {
  case "$1" in
    fuzz_serve_http) cat fuzz/http.dict fuzz/json.dict >"$build/serve_http.dict" && echo "$build/serve_http.dict" ;;
    *) echo fuzz/json.dict ;;
  esac
}

failed=()
for fuzzer in fuzz_design_reader fuzz_targets_reader fuzz_study_inputs fuzz_serve_http; do
  corpus="$build/corpus/$fuzzer"
  artifacts="$build/artifacts/$fuzzer"
  rm -rf "$corpus" "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  cp fuzz/corpus/"$fuzzer"/* "$corpus"/
  for f in $(seeds_of "$fuzzer"); do cp "$f" "$corpus/shipped_$(basename "$f")"; done
  log="$build/$fuzzer.log"
  echo "fuzz.sh: $fuzzer for $seconds s ($(ls "$corpus" | wc -l) seeds), log $log"
  rc=0
  "$build/fuzz/$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -dict="$(dict_of "$fuzzer")" -artifact_prefix="$artifacts/" -print_final_stats=1 "$corpus" >"$log" 2>&1 || rc=$?
  grep -E '^(stat::number_of_executed_runs|stat::peak_rss_mb)|^#[0-9]+[[:space:]]*DONE' "$log" | sed 's/^/  /' || true
  reproducers=$(find "$artifacts" -type f)
  if [ "$rc" -ne 0 ] || [ -n "$reproducers" ]; then
    echo "fuzz.sh: $fuzzer FAILED (exit $rc); the report:" >&2
    grep -E -A30 '^==[0-9]+==ERROR|runtime error:|==slasim-fuzz==|ALARM|out-of-memory|deadly signal|LeakSanitizer' "$log" | head -60 >&2 || tail -40 "$log" >&2
    for r in $reproducers; do echo "fuzz.sh: reproducer $r (rerun: $build/fuzz/$fuzzer $r)" >&2; done
    failed+=("$fuzzer")
  fi
done

echo "fuzz.sh: done in $(($(date +%s) - start)) s"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: no crash, leak or timeout"
