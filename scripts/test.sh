#!/usr/bin/env bash
# Installs what is needed, builds, and runs every test: the Release build, the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, a smoke batch of the command-line program, and
# the cluster scripts on a real single-node Slurm (scripts/test-cluster.sh).
# This is what CI runs (.ci/run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# Each stage's start is printed with the seconds since this script began, so a slow stage shows.
stage() { echo "== $1 (at ${SECONDS} s)"; }
scripts/install-deps.sh

stage "Formatting (clang-format, .clang-format at the top)"
git ls-files 'engine/*.cpp' 'engine/*.h' 'headless/*.cpp' 'headless/*.h' 'viewer/*.cpp' 'viewer/*.h' \
  'tests/*.cpp' 'tests/*.h' 'bench/*.cpp' | xargs clang-format --dry-run --Werror

stage "Release build and tests"
scripts/build.sh build
(cd build && ctest --output-on-failure -j"$(nproc)")

stage "ASan/UBSan build and tests"
# The viewer's window and the benchmarks stay out of this build (the window is tested under
# Xvfb above; Mesa's own allocations are not ours to check). Everything else is built with -Og:
# instrumented code costs about twice as long to optimise at -O1 or -O2 (headless/cmd_study.cpp:
# 23.8 s at -O2, 13.9 s at -Og), while the tests' time depends little on it, the simulation's
# inner loop being Debian's optimised Box2D (CI on 2 cores: this build 6 min 28 s against
# 12 min 49 s at -O2, its tests 3 min 57 s against 3 min 48 s).
scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-Og \
  -DCLOGBOX_SANITIZE=ON -DCLOGBOX_BENCH=OFF -DCLOGBOX_VIEWER=OFF
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0" \
  ctest --output-on-failure -j"$(nproc)" -LE gui)

stage "Smoke test: a trimmed reproduce --preset quick (small silo, two apertures, two runs)"
out=$(mktemp -d)
build/headless/clogbox reproduce --preset quick --runs 2 --apertures 3,3.5 \
  --grains 150 --width 10 --height 25 --out "$out/quick"
for f in runs.csv summary.csv distribution.csv metadata.json figure2.png figure3.png \
  figure1_montage.png; do
  test -s "$out/quick/$f" || { echo "smoke reproduce did not write $f"; exit 1; }
done

stage "Smoke test: a two-arm study on a small silo, then its report"
cat >"$out/study.json" <<'JSON'
{"runs": 2, "set": {"grains": 150, "width": 10, "height": 25, "clog-timeout": 1},
 "sweeps": [{"name": "sq", "shapes": "square", "apertures": "3"}],
 "arms": [{"name": "default"}, {"name": "walls-box", "set": {"walls": "box"}}]}
JSON
build/headless/clogbox study "$out/study.json" --out "$out/study" --quiet --threads 2 >/dev/null
build/headless/clogbox study "$out/study.json" --out "$out/study" --report --no-figure >/dev/null
for arm in default walls-box; do
  grep -q "^$arm,square,3,2," "$out/study/study.csv" || { echo "study.csv lacks arm $arm"; exit 1; }
done

stage "clogbox validate --quick: the paper's claims on a small silo (a failing claim is shown)"
status=0
build/headless/clogbox validate --quick --quiet --threads 2 | tee "$out/validate.txt" || status=$?
[ "$status" -le 1 ] || { echo "validate --quick exited $status"; exit 1; }
for claim in disks-vs-polygons triangles-vs-polygons heptagons-vs-disks j15-ordering; do
  grep -q "^$claim " "$out/validate.txt" || { echo "validate printed no verdict for $claim"; exit 1; }
done
[ "$status" -eq 0 ] || echo "note: a claim of the paper FAILS at this sample size (above)"
rm -rf "$out"

stage "Cluster test: the Slurm scripts of assets/cluster on a single-node Slurm started here"
scripts/test-cluster.sh build/headless/clogbox
echo "all tests passed (${SECONDS} s)"
