#!/bin/sh
# Runs the libFuzzer targets of a -DUSV_FUZZ=ON build, one run per target, and prints a line
# per target: executions, seconds, and whether it crashed. Crash inputs are kept in
# <work>/artifacts; the grown corpus in <work>/corpus/<target> (the committed seeds in
# tests/fuzz/corpus are read, never written).
#
#   tests/fuzz/run_fuzz.sh --build build-fuzz            configure + build with clang, then
#                                                        run every target for 10^6 executions
#   run_fuzz.sh --bin DIR --work DIR (--runs N | --seconds S) TARGET...
#   TARGET: an IDL type of fuzz_cdr_types.hpp (e.g. NavRaw) or "config".
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
bin="" work="" runs="" seconds="" build=""
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [ -n "$build" ]; then
  cmake -S "$source_dir" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_COMPILER=clang -DUSV_FUZZ=ON -DUSV_WARNINGS_AS_ERRORS=OFF \
    -DUSV_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$build" -j2 --target fuzz
  exec cmake --build "$build" --target fuzz_long
fi
[ -n "$bin" ] && [ -n "$work" ] && [ $# -gt 0 ] || { sed -n '2,11p' "$0"; exit 2; }
if [ -n "$runs" ]; then budget="-runs=$runs"; else budget="-max_total_time=${seconds:-10}"; fi
mkdir -p "$work/artifacts"
status=0
for target in "$@"; do
  mkdir -p "$work/corpus/$target"
  if [ "$target" = config ]; then
    binary="$bin/usv_fuzz_config"
    seeds="$here/corpus/config $source_dir/config"
    # YAML inputs stay small; no leak checks (yaml-cpp keeps static state).
    extra="-max_len=4096 -dict=$here/yaml.dict"
  else
    binary="$bin/usv_fuzz_cdr"
    seeds="$here/corpus/cdr/$target"
    extra=""
  fi
  log="$work/$target.log"
  set +e
  # shellcheck disable=SC2086
  USV_FUZZ_TYPE=$target "$binary" $budget $extra -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$target-" "$work/corpus/$target" $seeds >"$log" 2>&1
  rc=$?
  set -e
  done_line=$(grep -E '^Done [0-9]+ runs in [0-9]+ second' "$log" | tail -1 || true)
  execs=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}' | tail -1)
  secs=$(echo "$done_line" | awk '{print $5}')
  if [ $rc -eq 0 ]; then result=ok; else result="CRASH (rc $rc, see $log)"; status=1; fi
  printf '%-18s execs %-10s seconds %-6s %s\n' "$target" "${execs:-?}" "${secs:-?}" "$result"
done
exit $status
