#!/usr/bin/env bash
# Checks deploy/docker-compose.yml with `docker-compose config` (the file parses and resolves)
# and that it starts the eight services of usv-stack with the stack's options. Containers
# are not run. Exit 77 (skipped) when docker-compose is not installed.
#   check_compose.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
if ! command -v docker-compose >/dev/null 2>&1; then
  echo "docker-compose not installed (deploy/packages.txt lists it): skipped"
  exit 77
fi
resolved=$(cd "$source_dir" && USV_SCENARIO=normal USV_SEED=3 \
  docker-compose -f deploy/docker-compose.yml config)
for exe in usv-recorder usv-nav-ingest usv-auv-tracker usv-planner usv-guidance usv-controller \
           usv-jet-gateway usv-simulator; do
  line=$(printf '%s\n' "$resolved" | tr -s ' \n' ' ' | grep -o "/opt/usv/bin/$exe [^:]*" || true)
  [ -n "$line" ] || { echo "compose does not start $exe"; exit 1; }
  for option in "--scenario /opt/usv/config/scenarios/normal.yaml" "--clock sim" "--domain 0"; do
    case "$line" in *"$option"*) ;; *) echo "$exe: missing '$option'"; exit 1 ;; esac
  done
done
printf '%s\n' "$resolved" | grep -q -- "--seed 3" || { echo "simulator seed not passed"; exit 1; }
echo "docker-compose config: 8 services OK"
