#!/usr/bin/env bash
# README command 1: install, build and run the main job.
#
#   deploy/run-mission.sh
#
# Until the process stack lands, the main job is the loopback DDS smoke pair: one process
# publishes navigation state at 10 Hz with a 0.5 s pause, the other reports the deadline
# misses and the recovery.
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${USV_BUILD_DIR:-$repo_root/build}"
case "${1:-}" in
  -h|--help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
esac
"$repo_root/deploy/setup.sh" --build-dir "$build_dir"

domain=$(( ($$ % 200) + 10 ))
bin="$build_dir/bin"
"$bin/usv-dds-smoke" --role sub --domain "$domain" --duration 20 --exit-after-recovery 5 &
sub=$!
"$bin/usv-dds-smoke" --role pub --domain "$domain" --duration 3 --pause-at 1 --pause 0.5
wait "$sub"
echo "[mission] smoke pair done: the receiver above reported the deadline misses and the recovery"
