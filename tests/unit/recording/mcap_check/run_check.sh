#!/usr/bin/env bash
# Interoperability test: a recording written by sas::recording (test_recording's
# McapInterop.WritesFixture) is read with the npm package @mcap/core, which must report the same
# message count, topics, schema names and per-topic counts, with every CRC checked.
# Usage: run_check.sh TEST_BINARY CHECK_SOURCE_DIR WORK_DIR [GTEST_TEST]
# GTEST_TEST (default McapInterop.WritesFixture) is the test that writes the fixture and its
# expected JSON when SAS_MCAP_FIXTURE_OUT is set (test_voyage_tools: VoyageMcapInterop...).
set -euo pipefail
test_binary=$1
check_dir=$2
work_dir=$3
fixture_test=${4:-McapInterop.WritesFixture}

fail() {
  echo "mcap_check: FAILED: $*" >&2
  exit 1
}

command -v node >/dev/null || fail "node is not installed (tools/install-deps.sh installs nodejs and npm)"
command -v npm >/dev/null || fail "npm is not installed (tools/install-deps.sh installs nodejs and npm)"

# Install the pinned packages once per lock file into the build tree.
mkdir -p "$work_dir"
cp "$check_dir/package.json" "$check_dir/package-lock.json" "$check_dir/check.mjs" "$work_dir/"
if ! cmp -s "$check_dir/package-lock.json" "$work_dir/node_modules/.sas-installed-lock" 2>/dev/null; then
  if ! (cd "$work_dir" && npm ci --no-audit --no-fund --loglevel=error >npm-ci.log 2>&1); then
    cat "$work_dir/npm-ci.log" >&2
    fail "npm ci could not install @mcap/core into $work_dir (is the npm registry reachable?)"
  fi
  cp "$check_dir/package-lock.json" "$work_dir/node_modules/.sas-installed-lock"
fi

rm -f "$work_dir/fixture.mcap" "$work_dir/fixture.expected.json"
SAS_MCAP_FIXTURE_OUT="$work_dir/fixture.mcap" "$test_binary" \
  --gtest_filter="$fixture_test" >"$work_dir/fixture.log" 2>&1 ||
  { cat "$work_dir/fixture.log" >&2; fail "$fixture_test could not write the fixture"; }
[[ -s "$work_dir/fixture.mcap" && -s "$work_dir/fixture.expected.json" ]] ||
  fail "$fixture_test wrote no fixture (SAS_MCAP_FIXTURE_OUT ignored?)"

node "$work_dir/check.mjs" "$work_dir/fixture.mcap" "$work_dir/fixture.expected.json"
