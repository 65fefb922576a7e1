#!/usr/bin/env bash
# README command 2: install, build, check formatting and run the whole test suite with ctest.
# Long targets (soak, large campaigns, blind-test sets) carry the ctest label `long` and are
# excluded here; run them with `ctest --test-dir build -L long`.
#
#   deploy/run-tests.sh [extra ctest arguments]
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${USV_BUILD_DIR:-$repo_root/build}"
case "${1:-}" in
  -h|--help) sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
esac

"$repo_root/deploy/setup.sh" --build-dir "$build_dir"
echo "[tests] format check"
cmake --build "$build_dir" --target format-check
echo "[tests] ctest"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" -LE long "$@"
