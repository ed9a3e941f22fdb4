#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds everything
# (libraries, tools, tests, benchmarks) and runs the whole test suite. Rendering tests run under
# xvfb-run so they have an X display; benchmarks are built but not run (see docs/PERFORMANCE.md).
set -euo pipefail
cd "$(dirname "$0")"
# CI builds a fresh clone, whose compiler cache is empty: a cold ccache only adds a preprocessor
# pass to every file (+1.1 to 1.4 s on a 6.6 s PCL file here), so CI compiles without it.
if [ -n "${CI:-}" ]; then export CCACHE_DISABLE=1; fi
scripts/setup.sh
cmake --build build -j "$(nproc)"
cd build
if command -v xvfb-run >/dev/null; then
  # -noreset: Xvfb otherwise resets whenever its last client leaves, refusing connections for a
  # moment; with tests in parallel one test's connect can fall into another's last close.
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j "$(nproc)" --timeout 600
else
  ctest --output-on-failure -j "$(nproc)" --timeout 600
fi
