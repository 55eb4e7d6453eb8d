#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the tools need. Idempotent and quiet:
# on a machine that has them all it only asks dpkg and returns. With --demo, only what the
# service and the CLI need to build and run (tools/demo.sh): no Slurm, clang or node.
set -euo pipefail
demo_only=false
[[ "${1:-}" == "--demo" ]] && demo_only=true

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libprotobuf-dev protobuf-compiler
  libspdlog-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libcli11-dev
  zlib1g-dev
  libcairo2-dev
  libboost-dev  # Boost.Beast (header-only): the bridge web display's HTTP + WebSocket server
)
if ! $demo_only; then
  packages+=(
    slurmctld slurmd slurm-client  # the survey's single-node Slurm test (auth/none, no munge)
    python3-yaml  # the Kubernetes Job manifests' schema test (tests/deploy/check_k8s_jobs.py)
    clang libclang-rt-14-dev  # tools/fuzz.sh: libFuzzer and the sanitizers
    chromium  # the bridge web page's browser tests (headless, driven by playwright-core)
  )
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
# node and npm for the recording interop test (npm ci installs @mcap/core into the build tree).
# Asked for as commands: a nodejs from NodeSource ships its own npm (Debian's npm would clash).
if ! $demo_only && { ! command -v node >/dev/null || ! command -v npm >/dev/null; }; then
  missing+=(nodejs npm)
fi
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq >/dev/null
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
