#!/usr/bin/env bash
# The whole test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (gcc, -O1 as ASan
# recommends, in build-asan/), leak detection on, halting on the first report. Every report of any
# process (the test executables and the build/rebay runs they start) is also written under
# build-asan/sanitizer-reports/; the script fails if any of them holds a report. LeakSanitizer
# suppressions (third-party libraries only): scripts/lsan-suppressions.txt.
# Benchmarks are left out (REBAY_BUILD_BENCH=OFF); every test runs. Extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${REBAY_JOBS:-$(nproc)}"
dir="${REBAY_ASAN_DIR:-$root/build-asan}"
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
start=$(date +%s)
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" -DREBAY_SANITIZE=ON -DREBAY_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build "$dir" -j "$jobs"
built=$(date +%s)

reports="$dir/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
# exitcode 86/87: a sanitizer report never looks like rebay's own exit codes (1 user error, 2 internal).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:exitcode=86:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:log_path=$reports/asan"
# (no log_path for UBSan: with ASan linked in, gcc 12 then drops the report; it goes to stderr, and
# exit code 87 fails the test)
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
export LSAN_OPTIONS="exitcode=86:suppressions=$root/scripts/lsan-suppressions.txt"
status=0
(cd "$dir" && ctest --output-on-failure -j "$jobs" "$@") || status=$?
end=$(date +%s)

# A log holding only LSan's "Suppressions used" statistics is not a report.
if grep -lE "ERROR: |runtime error:|SUMMARY: " "$reports"/* > "$dir/sanitizer-reports.txt" 2> /dev/null; then
  echo "run-sanitizers: sanitizer reports:"
  while read -r f; do echo "== $f"; cat "$f"; done < "$dir/sanitizer-reports.txt"
  status=1
fi
echo "run-sanitizers: build $((built - start)) s, tests $((end - built)) s, status $status"
exit $status
