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

usage() { sed -n '2,7p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --build-type) build_type="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done

log() { printf '[setup] %s\n' "$*"; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    echo "setup.sh: need root to run: $*" >&2
    exit 1
  fi
}

apt_updated=0
apt_install() {
  if [ "$apt_updated" -eq 0 ]; then
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    apt_updated=1
  fi
  log "installing: $*"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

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
  else
    apt_install "${missing[@]}"
  fi
  # Node.js runs the reference MCAP reader in the tests. Any node with npm will do (a
  # machine may already have one from elsewhere); otherwise Debian's.
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    apt_install nodejs npm
  fi
}

# The reference MCAP reader (TypeScript, from the npm registry) that the tests use to check
# our recordings independently, and playwright-core, which drives Debian's chromium in the
# report test (it never downloads a browser). Installed into the build tree without a lock
# file, both in one npm call (a second --no-save install would prune the first).
install_node_tools() {
  local tools="$build_dir/tools"
  if [ ! -f "$tools/node_modules/@mcap/core/package.json" ] ||
     [ ! -f "$tools/node_modules/playwright-core/package.json" ]; then
    log "installing @mcap/core (reference MCAP reader) and playwright-core into $tools"
    mkdir -p "$tools"
    if ! PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --no-save --no-package-lock --no-audit \
      --no-fund --prefix "$tools" @mcap/core@2.2.2 playwright-core@1.66.0 \
      > "$tools/npm-install.log" 2>&1; then
      cat "$tools/npm-install.log" >&2
      echo "setup.sh: could not install the node tools from the npm registry (log above)" >&2
      exit 1
    fi
  fi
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
mkdir -p "$build_dir"
install_node_tools
build
log "done: executables in $build_dir/bin"
