#!/usr/bin/env bash
# Installs what the project needs from Debian 12 and builds it. Idempotent: packages already
# present are not touched, and the build is incremental. Called by run-mission.sh and
# run-tests.sh; can be run alone.
#
#   deploy/setup.sh [--build-dir DIR] [--build-type TYPE]
set -euo pipefail

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="${USV_BUILD_DIR:-$repo_root/build}"
build_type="${USV_BUILD_TYPE:-RelWithDebInfo}"

usage() {
  sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --build-type) build_type="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done

log() { printf '[setup] %s\n' "$*"; }

install_packages() {
  local wanted missing=()
  wanted=$(grep -v '^\s*#' "$repo_root/deploy/packages.txt" | awk 'NF {print $1}')
  for pkg in $wanted; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "all Debian packages present"
    return
  fi
  log "installing: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo="sudo"
    else
      echo "setup.sh: packages missing (${missing[*]}) and not root; run as root or install them" >&2
      exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  log "packages installed"
}

build() {
  if [ ! -f "$build_dir/build.ninja" ]; then
    log "configuring $build_dir ($build_type)"
    cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
  fi
  log "building (incremental)"
  cmake --build "$build_dir" -j "$(nproc)"
}

install_packages
build
log "done: executables in $build_dir/bin"
