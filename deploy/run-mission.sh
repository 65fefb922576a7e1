#!/usr/bin/env bash
# README command 1: install, build and run the main job: a full simulated recovery through the
# process stack. All eight services (nav ingest, AUV tracker, planner, guidance, controller,
# jet gateway, simulator, recorder) start as separate processes on loopback DDS; the simulator
# runs in synchronous mode (it steps as soon as the chain has answered), the normal scenario
# (the thesis's normal operating conditions), seed 1. It prints each phase change and the
# outcome, and leaves an MCAP recording of every topic.
#
#   deploy/run-mission.sh [extra usv-stack arguments, e.g. --seed 7 or --scenario FILE]
#
# Exit code: usv-stack's (0 recovered, 1 mission failed, 3 a process died).
set -euo pipefail
repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${USV_BUILD_DIR:-$repo_root/build}"
case "${1:-}" in
  -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
esac
"$repo_root/deploy/setup.sh" --build-dir "$build_dir"

mkdir -p "$repo_root/recordings"
echo "[mission] starting the process stack (normal scenario, synchronous mode)"
exec "$build_dir/bin/usv-stack" --scenario "$repo_root/config/scenarios/normal.yaml" --sync \
  --seed 1 --record "$repo_root/recordings/mission-normal-seed1.mcap" "$@"
