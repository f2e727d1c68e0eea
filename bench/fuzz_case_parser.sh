#!/usr/bin/env bash
# Fuzzes the case parser (tests/fuzz/fuzz_case_parser.cpp) with libFuzzer under ASan + UBSan for
# a bounded time, starting from the shipped cases. Fails (non-zero exit, reproducer saved in
# bench/results/fuzz-artifacts/) on any crash, sanitizer report, leak, hang (> 10 s on one
# input) or out-of-memory (> 2 GB). Prints executions, speed and coverage.
# usage: bash bench/fuzz_case_parser.sh [seconds=60]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++-14 > /dev/null && [ -f /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ] \
  || bash scripts/setup.sh --fuzz
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j"$(nproc)" > /dev/null
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp cases/*.toml "$corpus/"
mkdir -p bench/results/fuzz-artifacts
log=$(mktemp)
set +e
# halt_on_error: every UBSan report but the one suppressed (tests/fuzz/ubsan.supp) stops the run.
UBSAN_OPTIONS="suppressions=tests/fuzz/ubsan.supp:halt_on_error=1:print_stacktrace=1" \
./build-fuzz/fuzz_case_parser "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -detect_leaks=1 -print_final_stats=1 -artifact_prefix=bench/results/fuzz-artifacts/ > "$log" 2>&1
rc=$?
set -e
grep -E "^(#[0-9]+ +DONE|Done|stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb)" "$log" || true
grep -E "cov: [0-9]+" "$log" | tail -1
if [ $rc -ne 0 ]; then
  grep -E "ERROR|SUMMARY|==[0-9]+==" "$log" | head -20
  echo "fuzz_case_parser: FAILED (exit $rc); reproducer in bench/results/fuzz-artifacts/"
  exit 1
fi
rmdir bench/results/fuzz-artifacts 2>/dev/null || true
echo "fuzz_case_parser: no crash, hang, leak or sanitizer report in ${seconds} s (clang-14 libFuzzer, ASan + UBSan)"
