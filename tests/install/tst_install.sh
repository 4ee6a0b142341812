#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves the prefix, and runs the installed starcal-cli
# and starcal (offscreen) from there: they must find the catalogue installed with them, not the
# source tree's copy (issue 12, item 9).
#   tst_install.sh BUILD_DIR WORK_DIR HAVE_GUI(0|1)
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
build=$1 work=$2 gui=$3
fail() { echo "tst_install: FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/first" >"$work/install.log" || fail "cmake --install (see $work/install.log)"
mv "$work/first" "$work/moved"
p=$(cd "$work/moved" && pwd -P)
unset STARCAL_CATALOG_DIR
export QT_QPA_PLATFORM=offscreen

files=(bin/starcal-cli bin/starcal-simdevice share/starcal/catalog/bsc5.csv
       share/man/man1/starcal-cli.1 share/man/man1/starcal-simdevice.1)
if [ "$gui" = 1 ]; then
  files+=(bin/starcal share/applications/io.github.starcal.StarCal.desktop
          share/icons/hicolor/scalable/apps/io.github.starcal.StarCal.svg
          share/metainfo/io.github.starcal.StarCal.metainfo.xml)
fi
for f in "${files[@]}"; do [ -s "$p/$f" ] || fail "$f not installed"; done
grep -q '^Exec=starcal' "$p/share/applications/io.github.starcal.StarCal.desktop" 2>/dev/null || [ "$gui" != 1 ] ||
  fail ".desktop has no Exec=starcal"
if command -v appstreamcli >/dev/null && [ "$gui" = 1 ]; then
  appstreamcli validate --no-net "$p/share/metainfo/io.github.starcal.StarCal.metainfo.xml" >"$work/appstream.log" 2>&1 ||
    { cat "$work/appstream.log" >&2; fail "AppStream metainfo does not validate"; }
fi
if command -v man >/dev/null; then
  for m in starcal-cli starcal-simdevice; do
    MANWIDTH=80 man -l "$p/share/man/man1/$m.1" 2>&1 | grep -q "^NAME" || fail "man page $m.1 does not render"
  done
fi

cat="$p/share/starcal/catalog/bsc5.csv"
# The CLI's sky command names the catalogue it read.
out=$("$p/bin/starcal-cli" sky --site 108.9,34.2,400 --utc 2025-06-15T14:00:00Z --star HR7001) || fail "installed starcal-cli sky failed: $out"
grep -qF "catalogue $cat " <<<"$out" || fail "starcal-cli sky did not read $cat: $(grep catalogue <<<"$out")"
# A scenario's "bundled" catalogue (sky-wide) too.
"$p/bin/starcal-cli" stars --preset sky-wide >"$work/stars.txt" 2>&1 || fail "installed starcal-cli stars failed: $(cat "$work/stars.txt")"
"$p/bin/starcal-simdevice" --help >/dev/null 2>&1 || true
if [ "$gui" = 1 ]; then
  "$p/bin/starcal" --preset sky-narrow --run --screenshot "$work/shot.png" --quit >"$work/gui.log" 2>&1 ||
    fail "installed starcal failed: $(cat "$work/gui.log")"
  [ -s "$work/shot.png" ] || fail "installed starcal wrote no screenshot"
fi

# Spoil the installed copy: the programs must now fail naming it (the source tree's copy is intact).
cp "$cat" "$work/bsc5.keep"
printf 'not,a,catalogue\n1,2\n' >"$cat"
if "$p/bin/starcal-cli" stars --preset sky-wide >"$work/stars-bad.txt" 2>&1; then fail "starcal-cli read another catalogue than $cat"; fi
grep -qF "$cat" "$work/stars-bad.txt" || fail "the error does not name $cat: $(cat "$work/stars-bad.txt")"
if [ "$gui" = 1 ]; then
  if "$p/bin/starcal" --preset sky-narrow --run --quit >"$work/gui-bad.log" 2>&1; then fail "starcal read another catalogue than $cat"; fi
fi
cp "$work/bsc5.keep" "$cat"
rm -rf "$work"
echo "tst_install: installed, moved to $p; the installed programs (GUI: $gui) read $cat"
