#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) in build-fuzz/ and runs each one.
#   scripts/fuzz.sh                 every harness for 60 s
#   scripts/fuzz.sh -runs=1000000   every harness for a million executions
#   scripts/fuzz.sh -max_total_time=1800 fuzz_pcd fuzz_rules
# Per harness it prints the executions, the seconds, the rate, the final coverage (edges, cov) and
# features (ft), the start time (UTC) and the result; a finding (crash, leak, timeout, out of
# memory) is written to build-fuzz/findings/<harness>/ and the script exits 1. Findings become
# regression inputs: the file in tests/fuzz/corpus/<harness>/ and a case in
# tests/tools/hostile_corpus.cpp.
set -euo pipefail
cd "$(dirname "$0")/.."
limit="-max_total_time=60"
harnesses=()
for a in "$@"; do
  case "$a" in
    -*) limit="$a" ;;
    *) harnesses+=("$a") ;;
  esac
done
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang (apt-get install clang libclang-rt-14-dev)"; exit 2; }
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPCL_TERRAIN_FUZZ=ON "${launcher[@]}" \
  -DPCL_TERRAIN_BUILD_TESTS=ON -DPCL_TERRAIN_BUILD_BENCHMARKS=OFF -DPCL_TERRAIN_BUILD_APPS=OFF \
  -DPCL_TERRAIN_BUILD_PYTHON=OFF -DPCL_TERRAIN_OPTIONAL_MODULES="sim;stepfield;driving;texton" >/dev/null
if [ ${#harnesses[@]} -eq 0 ]; then
  mapfile -t harnesses < <(ls tests/fuzz/corpus)
fi
nice -n 5 cmake --build build-fuzz -j "$(nproc)" --target "${harnesses[@]}"
status=0
# quarantine_size_mb: ASan keeps freed memory in a 256 MB quarantine by default, which counts
# toward -rss_limit_mb and made the cloud harnesses "run out of memory" after a few thousand inputs.
# LSan: the suppressions of scripts/lsan.supp (Debian's uninstrumented VTK, Mesa, fontconfig only).
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:quarantine_size_mb=32
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for h in "${harnesses[@]}"; do
  work=build-fuzz/corpus/$h findings=build-fuzz/findings/$h
  mkdir -p "$work" "$findings"
  log=build-fuzz/$h.log
  started=$(date -u +%Y-%m-%dT%H:%MZ) t0=$SECONDS
  # -rss_limit_mb: a reader that balloons is a finding too (the tools promise 256 MB for small files).
  # -malloc_limit_mb: one allocation over 256 MB is reported inside the call that makes it, so the
  # input is written with its bytes (an RSS-limit kill found by libFuzzer's watchdog thread between
  # inputs can leave an empty oom- file that cannot be replayed, issue 30).
  if build-fuzz/tests/fuzz/$h "$work" tests/fuzz/corpus/$h "$limit" -rss_limit_mb=512 -malloc_limit_mb=256 \
      -timeout=20 -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1; then
    result=clean
  else
    result="FINDING (see $findings, $log)"
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  # libFuzzer's own seconds ("Done N runs in S seconds"); a run stopped by a finding has no such
  # line, so then the wall-clock seconds of the whole run.
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || true)
  secs=${secs:-$((SECONDS - t0))}
  rate=$(( secs > 0 ? runs / secs : runs ))
  # Coverage: the last status line's counters (#N ... cov: E ft: F ...), edges and features.
  last=$(grep -E '^#[0-9]+.* cov: [0-9]+' "$log" | tail -n 1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  printf '%-22s %12s executions %6s s %8s exec/s  cov %6s  ft %7s  %s  %s\n' \
    "$h" "$runs" "${secs:-0}" "$rate" "${cov:-?}" "${ft:-?}" "$started" "$result"
done
exit $status
