#!/usr/bin/env bash
# StarCal set-up on a fresh Debian 12 machine.
#   scripts/setup.sh run    install what is missing, build, run the main job
#   scripts/setup.sh test   install what is missing, build, run every test (not the benchmarks)
#   scripts/setup.sh bench  build and run the benchmarks
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
BUILD="${STARCAL_BUILD_DIR:-build}"
JOBS="${STARCAL_JOBS:-$(nproc)}"

bash scripts/install-deps.sh
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j "$JOBS"

case "$mode" in
  run)
    mkdir -p out
    if [ -x "$BUILD/app/starcal" ]; then
      # The workbench on the paper's default plan. Without a display it runs the same preset in
      # its scripted mode and writes a screenshot and a PDF report instead.
      if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
        exec "$BUILD/app/starcal" --preset paper-group1
      else
        "$BUILD/app/starcal" -platform offscreen --preset paper-group1 --run \
          --screenshot out/paper-group1.png --report out/paper-group1.pdf --quit
        echo "no display: wrote out/paper-group1.png and out/paper-group1.pdf" >&2
      fi
    fi
    "$BUILD/app/starcal-cli" run --preset paper-group1 --out out/paper-group1
    ;;
  test)
    cd "$BUILD"
    ctest --output-on-failure -LE bench -j "$JOBS"
    ;;
  bench)
    cd "$BUILD"
    ctest --output-on-failure -L bench -V
    ;;
  *)
    echo "usage: scripts/setup.sh run|test|bench" >&2
    exit 2
    ;;
esac
