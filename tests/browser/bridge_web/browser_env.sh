# Shared by the bridge web page's browser test and load benchmark (sourced): checks for node, npm
# and Chromium, installs playwright-core (pinned in package-lock.json) into a work folder with
# npm ci once per lock file, and locks a DDS domain id of the process's own (the lock files of
# sas::dds_common::DomainIdLock, ids 100..199; the lock lasts as long as the process).
browser_env_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

fail() {
  echo "${browser_env_name:-bridge_web}: FAILED: $*" >&2
  exit 1
}

# require_browser_tools BIN_DIR: node, npm, Chromium ($SAS_CHROMIUM, default /usr/bin/chromium).
require_browser_tools() {
  command -v node >/dev/null || fail "node is not installed (tools/install-deps.sh installs nodejs and npm)"
  command -v npm >/dev/null || fail "npm is not installed (tools/install-deps.sh installs nodejs and npm)"
  chromium=${SAS_CHROMIUM:-/usr/bin/chromium}
  [[ -x "$chromium" ]] || fail "$chromium is missing (tools/install-deps.sh installs Debian's chromium)"
  [[ -x "$1/sas" ]] || fail "build sas first ($1/sas is missing)"
}

# install_playwright WORK_DIR
install_playwright() {
  local work_dir=$1
  mkdir -p "$work_dir"
  cp "$browser_env_dir/package.json" "$browser_env_dir/package-lock.json" "$work_dir/"
  if ! cmp -s "$browser_env_dir/package-lock.json" "$work_dir/node_modules/.sas-installed-lock" 2>/dev/null; then
    if ! (cd "$work_dir" && npm ci --no-audit --no-fund --loglevel=error >npm-ci.log 2>&1); then
      cat "$work_dir/npm-ci.log" >&2
      fail "npm ci could not install playwright-core into $work_dir (is the npm registry reachable?)"
    fi
    cp "$browser_env_dir/package-lock.json" "$work_dir/node_modules/.sas-installed-lock"
  fi
}

# lock_domain: sets $domain to a DDS domain id no other test process holds.
lock_domain() {
  domain=""
  local id
  for id in $(seq 100 199); do
    exec {domain_lock_fd}>"${TMPDIR:-/tmp}/sas_dds_domain_$id.lock"
    if flock -n "$domain_lock_fd"; then
      domain=$id
      return
    fi
    exec {domain_lock_fd}>&-
  done
  fail "no free DDS domain id in 100..199"
}
