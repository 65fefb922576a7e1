#!/usr/bin/env bash
# Checks deploy/systemd with systemd-analyze verify: the units are copied to a scratch folder
# with the install paths (/opt/usv/bin, /etc/usv) pointed at this build, since verify checks
# that every ExecStart binary exists.
#   verify_systemd_units.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
source_dir=$1
binary_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/etc"
cp "$source_dir/deploy/systemd/usv.env" "$scratch/etc/usv.env"
for unit in "$source_dir"/deploy/systemd/*.service "$source_dir"/deploy/systemd/*.target; do
  sed -e "s|/opt/usv/bin|$binary_dir/bin|g" -e "s|/etc/usv/usv.env|$scratch/etc/usv.env|g" \
    "$unit" > "$scratch/$(basename "$unit")"
done
units=("$scratch"/*.service "$scratch"/*.target)
# Every unit hardened, restarted on failure, watched by systemd's watchdog (the service pings
# from its compute loop) and on UDP only (a restarted service must not meet a zombie
# shared-memory port).
for unit in "$scratch"/*.service; do
  for key in NoNewPrivileges=yes ProtectSystem=strict PrivateTmp=yes User=usv Restart=on-failure \
             Type=notify NotifyAccess=main WatchdogSec= Environment=USV_DDS_TRANSPORT=udp; do
    grep -q "^$key" "$unit" || { echo "$(basename "$unit"): missing $key"; exit 1; }
  done
done
output=$(SYSTEMD_LOG_LEVEL=warning systemd-analyze verify --man=no "${units[@]}" 2>&1 || true)
# verify cannot resolve the dedicated user on a machine where sysusers has not run; everything
# else it reports is a real problem.
problems=$(printf '%s\n' "$output" | grep -v -e '^$' -e "usv: .*user" -e "Failed to resolve user" || true)
if [ -n "$problems" ]; then
  printf '%s\n' "$problems"
  exit 1
fi
echo "systemd-analyze verify: ${#units[@]} units OK"
