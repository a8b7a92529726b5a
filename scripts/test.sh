#!/usr/bin/env bash
# tabula test suite: installs what is missing, builds with warnings as errors, runs every test,
# then builds the unit tests with AddressSanitizer + UBSan and runs them again.
#
#   scripts/test.sh              everything (what CI runs)
#   scripts/test.sh --quick      the release build's tests only
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=$(nproc)

scripts/setup.sh --no-build

echo "== release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTABULA_WERROR=ON >/dev/null
cmake --build build -j "$JOBS"
echo "== tests (release)"
ctest --test-dir build --output-on-failure -j "$JOBS"

[ "${1:-}" = "--quick" ] && exit 0

echo "== install, then build examples/ against the installed package (find_package(tabula))"
prefix=$(mktemp -d)
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples -B build-examples -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build build-examples -j "$JOBS"
build-examples/solve_pddl tests/data/pddl/gripper/domain.pddl tests/data/pddl/gripper/prob01.pddl \
  | grep -qx '; cost = 11'
TABULA_DATA_DIR="$prefix/share/tabula" build-examples/plan_scene data/scenes/paper_fig1.json | grep -q '^total cost '
TABULA_DATA_DIR="$prefix/share/tabula" build-examples/clear_scene data/scenes/paper_fig1.json | grep -qx 'cleared'
# the installed programs: the core runs solve, and finds the full program (libexec) for the rest
"$prefix/bin/tabula" solve tests/data/pddl/gripper/domain.pddl tests/data/pddl/gripper/prob01.pddl \
  --plan-file '' 2>/dev/null | grep -qx '; cost = 11 (unit cost)'
"$prefix/bin/tabula" --version | grep -qx 'tabula 0.1.0'
TABULA_DATA_DIR="$prefix/share/tabula" "$prefix/bin/tabula" plan data/scenes/paper_fig1.json \
  | grep -q '^plan: 9 steps, cost 87 (optimal)$'
# ... and the full program finds the installed PCL module (libexec) when it meets a cloud
"$prefix/bin/tabula" perceive tests/data/clouds/milk_cartoon_all_small_clorox.pcd | grep -q '"objects"'
rm -rf "$prefix"

echo "== sanitizer build (ASan + UBSan)"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTABULA_SANITIZE=ON -DTABULA_WERROR=ON \
  -DTABULA_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j "$JOBS" --target tabula_unit_tests  # only what -L unit runs
echo "== tests (sanitizers; label unit)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$JOBS" -L unit
