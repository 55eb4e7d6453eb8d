#!/usr/bin/env bash
# Browser test of the bridge web page (ctest label browser): bridge_page_check.mjs starts a real
# roll_advisor, `sas bridge --web` on 127.0.0.1 and `sas replay` of the bundled voyage in a DDS
# domain of its own, and drives Debian's /usr/bin/chromium headless with playwright-core.
# Screenshots and logs land in WORK_DIR (test artefacts, not committed).
# Usage: run_browser_test.sh BIN_DIR CHECK_SOURCE_DIR WORK_DIR
set -euo pipefail
bin_dir="$(cd "$1" && pwd)"
check_dir=$2
mkdir -p "$3"
work_dir="$(cd "$3" && pwd)"
browser_env_name=bridge_web_browser
source "$check_dir/browser_env.sh"

require_browser_tools "$bin_dir"
[[ -x "$bin_dir/roll_advisor" ]] || fail "build roll_advisor first"
install_playwright "$work_dir"
cp "$check_dir/bridge_page_check.mjs" "$work_dir/"
lock_domain
rm -f "$work_dir"/*.log "$work_dir"/*.png
root="$(cd "$check_dir/../../.." && pwd)"
cd "$work_dir"
exec node bridge_page_check.mjs --bin "$bin_dir" --root "$root" --domain "$domain" \
  --chromium "$chromium" --out "$work_dir"
