#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Issue 14's speed targets as the issue states them: ratios to the code of the day the issue was
# filed, measured in the same session on one core, then scaled by that day's figures (a 1000 s
# paper-group1 run 17.4 ms, the paper-plan prediction 4.8 ms; targets 8 ms and 1 ms).
#
#   bench/speed_ratio.sh [BASE_COMMIT] [ROUNDS]     (default 96f1650, 5 rounds)
#
# Builds starcal_core of BASE_COMMIT in a temporary worktree and of this checkout in build-speed/,
# links bench/speed_probe.cpp against each, and runs the two alternately (user CPU time of
# `run 40` and `predict 400`, medians of ROUNDS). The machine is shared: alternating keeps both
# under the same load, and the ratio is what counts. Needs git, cmake, g++ and the project's
# dependencies (scripts/install-deps.sh). Run on demand (ctest -L bench -R speed_ratio -V); not part of
# the test run. Exits 1 when a target is missed.
set -euo pipefail
BASE=${1:-96f1650}
ROUNDS=${2:-5}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d /tmp/starcal-speed.XXXXXX)
trap 'git -C "$ROOT" worktree remove --force "$WORK/base" >/dev/null 2>&1 || true; rm -rf "$WORK"' EXIT
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

build_probe() {  # source dir, build dir, output binary
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DSTARCAL_BUILD_GUI=OFF "${launcher[@]}" >/dev/null
  cmake --build "$2" -j2 --target starcal_core >/dev/null
  g++ -std=c++20 -O3 -DNDEBUG -I"$1/core" -I/usr/include/eigen3 "$ROOT/bench/speed_probe.cpp" \
    "$2/core/libstarcal_core.a" $(pkg-config --libs erfa) -pthread -o "$3"
}
git -C "$ROOT" worktree add --detach "$WORK/base" "$BASE" >/dev/null 2>&1
echo "building the base ($BASE) and this checkout ($(git -C "$ROOT" rev-parse --short HEAD))..."
build_probe "$WORK/base" "$WORK/base/build" "$WORK/probe-base"
build_probe "$ROOT" "$ROOT/build-speed" "$WORK/probe-new"

cpu() { /usr/bin/env time -f %U "$@" 2>&1 >/dev/null | tail -1; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
declare -A T
for r in $(seq "$ROUNDS"); do
  for which in base new; do
    T[run_$which]+=" $(cpu "$WORK/probe-$which" run 40)"
    T[predict_$which]+=" $(cpu "$WORK/probe-$which" predict 400)"
  done
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
report() {  # item, calls, figure of the issue's day (ms), target (ms)
  local b n
  b=$(echo "${T[$1_base]}" | median)
  n=$(echo "${T[$1_new]}" | median)
  awk -v w="$1" -v b="$b" -v n="$n" -v c="$2" -v f="$3" -v t="$4" -v bs="${T[$1_base]}" -v ns="${T[$1_new]}" 'BEGIN{
    r = b / n; printf "%-8s base%s s | new%s s | per call %.2f -> %.2f ms here | ratio %.2fx | on the issue day %.1f -> %.2f ms | target %g ms: %s\n",
      w, bs, ns, 1000*b/c, 1000*n/c, r, f, f/r, t, (f/r <= t ? "met" : "MISSED"); exit (f/r <= t ? 0 : 1) }'
}
status=0
report run 40 17.4 8 || status=1
report predict 400 4.8 1 || status=1
exit $status
