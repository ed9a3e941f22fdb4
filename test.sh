#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds everything
# (libraries, tools, tests, benchmarks) and runs the whole test suite. Rendering tests run under
# xvfb-run so they have an X display; benchmarks are built but not run (see docs/PERFORMANCE.md).
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
cmake --build build -j "$(nproc)"
cd build
if command -v xvfb-run >/dev/null; then
  xvfb-run -a ctest --output-on-failure -j "$(nproc)" --timeout 600
else
  ctest --output-on-failure -j "$(nproc)" --timeout 600
fi
