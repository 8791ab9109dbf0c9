#!/usr/bin/env bash
# Bounded fuzzing with libFuzzer (clang, ASan + UBSan, in build-fuzz/): each target of fuzz/ runs
# REBAY_FUZZ_SECONDS (default 45) from a working copy of its seed corpus fuzz/corpus/<target>/
# (the repository's corpus is only read). A crash, a leak, a sanitizer report or a timeout (20 s on one
# input) fails the script; the input is kept as build-fuzz/artifacts/<target>-crash-... and belongs in
# fuzz/regressions/<target>/ (replayed by ctest as fuzz_replay_<target>) once fixed.
# Prints, per target, the executions and the coverage (libFuzzer's cov: edges, ft: features) reached.
# Usage: scripts/run-fuzz.sh [target ...]   (default: all)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${REBAY_JOBS:-$(nproc)}"
dir="${REBAY_FUZZ_DIR:-$root/build-fuzz}"
seconds="${REBAY_FUZZ_SECONDS:-45}"
seed="${REBAY_FUZZ_SEED:-1}"  # a fixed seed: the same run explores the same inputs first
cc=clang-14; cxx=clang++-14
command -v "$cxx" > /dev/null || { cc=clang; cxx=clang++; }
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$root"/fuzz/fuzz_*.cpp; do t=$(basename "$f" .cpp); targets+=("${t#fuzz_}"); done
fi
if [ "${REBAY_FUZZ_SKIP_BUILD:-0}" != 1 ]; then  # REBAY_FUZZ_SKIP_BUILD=1: fuzz the targets already built
  mkdir -p "$dir"
  # -O1 without NDEBUG: fast to compile, and REBAY_ASSERT's internal invariants are checked while fuzzing.
  CC=$cc CXX=$cxx cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
    -DCMAKE_C_FLAGS_RELEASE=-O1 -DREBAY_FUZZ=ON -DREBAY_BUILD_TESTS=OFF \
    -DREBAY_BUILD_BENCH=OFF "${launcher[@]}" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
  cmake --build "$dir" -j "$jobs" --target "${targets[@]/#/fuzz_}"
fi

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "$dir/artifacts"
status=0
summary=""
for t in "${targets[@]}"; do
  work="$dir/corpus/$t"
  mkdir -p "$work"
  log="$dir/fuzz_$t.log"
  echo "run-fuzz: $t for $seconds s"
  if ! "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -seed="$seed" -timeout=20 -rss_limit_mb=3000 -max_len=8192 \
      -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t-" "$work" "$root/fuzz/corpus/$t" > "$log" 2>&1; then
    echo "run-fuzz: $t FAILED:"; tail -n 60 "$log"; status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -n 1 || echo "?")
  units=$(find "$work" -type f | wc -l)
  summary+=$(printf '%-15s %10s execs  %-22s corpus %s\n' "$t" "$execs" "$cov" "$units")$'\n'
done
echo "run-fuzz: target, executions, coverage (edges, features), corpus files after the run"
printf '%s' "$summary"
exit $status
