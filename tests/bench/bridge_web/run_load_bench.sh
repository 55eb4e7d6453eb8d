#!/usr/bin/env bash
# Load benchmark of the bridge web page: `sas bridge --web` on 127.0.0.1, BROWSERS isolated
# browser contexts of one headless Chromium on the page, and bridge_web_load_publisher giving it
# RATE risk updates a second for DURATION seconds over DDS shared memory in a domain of its own.
# Every page must receive every update once and in order (its seq numbers without a gap); the
# bridge process's resident memory is sampled every 5 s. Prints one JSON object of the figures.
# Usage: run_load_bench.sh BIN_DIR WORK_DIR [--browsers 20] [--rate-hz 10] [--duration-s 60]
set -euo pipefail
bin_dir="$(cd "$1" && pwd)"
mkdir -p "$2"
work_dir="$(cd "$2" && pwd)"
shift 2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
browser_env_name=bridge_web_load
source "$here/../../browser/bridge_web/browser_env.sh"

require_browser_tools "$bin_dir"
[[ -x "$bin_dir/bridge_web_load_publisher" ]] || fail "build bridge_web_load_publisher first"
install_playwright "$work_dir"
cp "$here/load_check.mjs" "$work_dir/"
lock_domain
cd "$work_dir"
exec node load_check.mjs --bin "$bin_dir" --domain "$domain" --chromium "$chromium" \
  --out "$work_dir" "$@"
