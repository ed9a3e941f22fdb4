#!/usr/bin/env bash
# The whole test suite on an AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/):
#   scripts/sanitize.sh             configure, build, run ctest (under xvfb-run when it exists)
# Debian's libraries are not instrumented; what they leak at exit is suppressed in
# scripts/lsan.supp, each line with its reason. Prints the wall time of the whole run.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/setup.sh >/dev/null  # the packages, and build/ configured as usual
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPCL_TERRAIN_SANITIZE=address,undefined \
  -DPCL_TERRAIN_BUILD_BENCHMARKS=OFF -DPCL_TERRAIN_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/ubsan.supp
cd build-asan
runner=""
command -v xvfb-run >/dev/null && runner="xvfb-run -a"
# Two scoped exceptions, each for tests that reach into Debian's uninstrumented libraries:
# - SAC: pcl::SACSegmentation's model is made inside Debian's libpcl_segmentation (built as C++14,
#   where Eigen's aligned operator new is malloc) and released by our C++17 code, where Eigen's
#   macro is empty and the global operator delete is used: ASan reports alloc-dealloc-mismatch for
#   the same glibc heap. Checked with alloc_dealloc_mismatch=0; every other check stays on.
# - GL: the volume view renders through Mesa's llvmpipe under xvfb; its threads' allocations come
#   back with stacks truncated inside libasan (uninstrumented Mesa, no frame pointers), so
#   lsan.supp's libGL lines cannot match them. Checked with leak detection off.
sac='HoughPlaneSegmentation|PclTutorial'
gl='VolumeView|AllViewsWithADisplay'
status=0
$runner ctest --output-on-failure -j "$(nproc)" --timeout 1200 -LE install -E "$sac|$gl" || status=1
ASAN_OPTIONS=$ASAN_OPTIONS:alloc_dealloc_mismatch=0 \
  ctest --output-on-failure -j "$(nproc)" --timeout 1200 -LE install -R "$sac" || status=1
ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0 \
  $runner ctest --output-on-failure -j "$(nproc)" --timeout 1200 -LE install -R "$gl" || status=1
echo "sanitize.sh: build + suite in $(( $(date +%s) - start )) s (status $status)"
exit $status
