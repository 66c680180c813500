#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, AddressSanitizer + UndefinedBehaviorSanitizer) in
# build-fuzz/ and runs each for SECONDS (default 60) on its corpus: the committed seeds in
# tests/fuzz/corpus/<target>/ (read only) and a working corpus in build-fuzz/corpus/<target>/
# that grows between runs. An input that breaks a contract or crashes is copied into
# tests/fuzz/corpus/<target>/ as a regression case (commit it with the fix) and the script
# exits 1. A summary (executions, coverage, corpus size) is written to build-fuzz/fuzz-summary.txt.
#
# Usage: tests/fuzz/run.sh [SECONDS] [TARGET...]      (targets: eng rse thrust_csv drag_table
#        sounding wind_csv loft ork weather flight_log; default all)
# Environment: LOFT_FUZZ_JOBS=N runs N targets at a time (default 1).
set -euo pipefail
seconds=${1:-60}
shift || true
root=$(cd "$(dirname "$0")/../.." && pwd)
build="$root/build-fuzz"
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(eng rse thrust_csv drag_table sounding wind_csv loft ork weather flight_log)
jobs=${LOFT_FUZZ_JOBS:-1}

CXX=${CXX:-clang++-14} CC=${CC:-clang-14} cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLOFT_FUZZ=ON -DLOFT_BUILD_GUI=OFF -DLOFT_BUILD_TESTS=OFF -DLOFT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target fuzz_all -j"${LOFT_BUILD_JOBS:-2}"

# The bundled library is read from resources/; leaks are checked (ASan's default on Linux).
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
run_one() {
  local t=$1 seeds="$root/tests/fuzz/corpus/$1" work="$build/corpus/$1" art="$build/artifacts/$1/"
  rm -rf "$art"
  mkdir -p "$work" "$art"
  local log="$build/fuzz-$t.log" rc=0
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$art" "$work" "$seeds" >"$log" 2>&1 || rc=$?
  local done_line execs
  done_line=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE|INITED)' "$log" | tail -1 || true)
  execs=$(grep -E 'stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
  local found=0
  for a in "$art"crash-* "$art"leak-* "$art"timeout-* "$art"oom-*; do
    [ -e "$a" ] || continue
    cp "$a" "$seeds/regression-$(basename "$a")"
    found=1
  done
  printf '%-11s rc=%-3s execs=%-10s %s\n' "$t" "$rc" "${execs:-?}" "$done_line"
  [ $rc -eq 0 ] && [ $found -eq 0 ]
}
export -f run_one
export root build seconds

: >"$build/fuzz-summary.txt"
status=0
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' >>"$build/fuzz-summary.txt" || status=1
sort -o "$build/fuzz-summary.txt" "$build/fuzz-summary.txt"
echo "fuzzing ${seconds} s per target ($(date -u +%FT%TZ), commit $(git -C "$root" rev-parse --short HEAD)):"
cat "$build/fuzz-summary.txt"
[ $status -eq 0 ] || echo "FAILED: see build-fuzz/fuzz-<target>.log; failing inputs were copied into tests/fuzz/corpus/<target>/regression-*"
exit $status
