#!/usr/bin/env bash
# The viewer's windowed checks, under a virtual X server (xvfb-run, Mesa llvmpipe):
#  1. a bad command-line value, an unwritable screenshot path: one clear line, exit 2, no window;
#  2. a small silo of squares run to its clog: the whole window saved as PNG, exit 0;
#  3. the PNG decoded: not blank, the panels are there, grains and the arch colour in the view;
#  4. the unclog protocol's clog: the line-of-sight grains ringed in their own colour;
#  5. with CLOGBOX=PATH/TO/clogbox: a small batch, one of its runs replayed with --replay (the
#     verdict "replayed exactly", exit 0; the arch and the green verdict line in the picture), and
#     a run the journal lacks refused with one line, exit 2.
# usage: [CLOGBOX=clogbox] screenshot_test.sh PATH/TO/clogbox-viewer PATH/TO/png_check [OUT_DIR]
set -euo pipefail
viewer=${1:?usage: $0 clogbox-viewer png_check [out_dir]}
check=${2:?usage: $0 clogbox-viewer png_check [out_dir]}
if [[ -n "${3:-}" ]]; then
  out=$3
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT  # kept only when the caller names the directory
fi
mkdir -p "$out"

# 1. Bad value.
set +e
"$viewer" --aperture -1 >"$out/bad.out" 2>"$out/bad.err"
status=$?
set -e
if [[ $status -ne 2 ]] || ! grep -q -- "aperture: -1" "$out/bad.err"; then
  echo "FAIL: --aperture -1 gave status $status, stderr: $(cat "$out/bad.err")" >&2
  exit 1
fi
echo "ok: bad value -> exit 2: $(head -n 2 "$out/bad.err" | tr '\n' ' ')"

# 1b. A screenshot path that cannot be written: refused at start (no window, no run), exit 2.
set +e
"$viewer" --screenshot /missing/dir/v.png --exit-after-clog >"$out/path.out" 2>"$out/path.err"
status=$?
set -e
if [[ $status -ne 2 ]] || [[ $(wc -l <"$out/path.err") -ne 1 ]] ||
  ! grep -q -- "--screenshot /missing/dir/v.png: directory /missing/dir does not exist" "$out/path.err"; then
  echo "FAIL: --screenshot /missing/dir/v.png gave status $status, stderr: $(cat "$out/path.err")" >&2
  exit 1
fi
echo "ok: unwritable screenshot path -> exit 2: $(cat "$out/path.err")"

# 2. Run to the clog. A narrow aperture (1.6 d) so a 150-grain silo clogs quickly and surely.
png="$out/clogged.png"
rm -f "$png"
xvfb-run -a -s "-screen 0 1280x800x24" \
  "$viewer" --shape square --aperture 1.6 --seed 2 --grains 150 --width 10 --height 25 \
  --clog-timeout 1 --auto-open --screenshot "$png" --exit-after-clog --zoom-aperture \
  --window-width 1280 --window-height 800 --timeout 240
[[ -s "$png" ]] || { echo "FAIL: no screenshot at $png" >&2; exit 1; }

# 3. What the picture shows.
"$check" "$png" --arch
echo "ok: $png"

# 4. The unclog protocol: after the clog the grains the next perturbation removes are ringed.
png="$out/unclog.png"
rm -f "$png"
xvfb-run -a -s "-screen 0 1280x800x24" \
  "$viewer" --protocol unclog --shape square --aperture 1.6 --seed 2 --grains 150 --width 10 \
  --height 25 --clog-timeout 1 --auto-open --screenshot "$png" --exit-after-clog --zoom-aperture \
  --window-width 1280 --window-height 800 --timeout 240
[[ -s "$png" ]] || { echo "FAIL: no screenshot at $png" >&2; exit 1; }
"$check" "$png" --arch --line-of-sight
echo "ok: $png"

# 5. --replay of a batch run: rebuilt from batch.json and its seed, checked against runs.csv.
if [[ -z "${CLOGBOX:-}" ]]; then
  echo "skip: --replay (set CLOGBOX to the clogbox program)"
  exit 0
fi
batch="$out/replay-batch"
rm -rf "$batch"
"$CLOGBOX" batch --shapes square --apertures 1.6 --runs 2 --seed 2 --grains 150 --width 10 \
  --height 25 --clog-timeout 1 --threads 1 --quiet --out "$batch" >/dev/null
png="$out/replay.png"
rm -f "$png"
xvfb-run -a -s "-screen 0 1280x800x24" \
  "$viewer" --replay "$batch" --shape square --aperture 1.6 --run 1 --zoom-aperture \
  --screenshot "$png" --exit-after-replay --window-width 1280 --window-height 800 \
  --timeout 240 >"$out/replay.out"
if ! grep -q "^replayed exactly: square at D = 1.6 run 1: " "$out/replay.out"; then
  echo "FAIL: --replay verdict: $(cat "$out/replay.out")" >&2
  exit 1
fi
"$check" "$png" --arch --replayed
echo "ok: $png: $(grep '^replayed' "$out/replay.out")"
set +e
"$viewer" --replay "$batch" --shape square --aperture 1.6 --run 5 >"$out/norun.out" 2>"$out/norun.err"
status=$?
set -e
if [[ $status -ne 2 ]] || [[ $(wc -l <"$out/norun.err") -ne 1 ]] ||
  ! grep -q "run 5: no journal line for square at D = 1.6" "$out/norun.err"; then
  echo "FAIL: --replay of a missing run gave status $status, stderr: $(cat "$out/norun.err")" >&2
  exit 1
fi
echo "ok: missing run -> exit 2: $(cat "$out/norun.err")"
