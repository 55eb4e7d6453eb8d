#!/usr/bin/env bash
# Builds the libFuzzer fuzzers of tests/fuzz (clang, -DSAS_FUZZ=ON: address and undefined
# behaviour sanitizers) into build-fuzz/ and runs each for a bounded time from its seed corpus in
# tests/fuzz/corpus/<fuzzer>/ (new inputs go to a temporary folder, the committed corpus is not
# changed). Fails on the first crash, leak, timeout or sanitizer report, naming the reproducer.
#
#   tools/fuzz.sh [--time SECONDS] [--build-dir DIR] [FUZZER ...]    (default 20 s, all fuzzers)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
time_s=20
build="$root/build-fuzz"
fuzzers=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --time) time_s="$2"; shift 2 ;;
    --build-dir) build="$2"; shift 2 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) fuzzers+=("$1"); shift ;;
  esac
done
if [[ ${#fuzzers[@]} -eq 0 ]]; then
  for dir in "$root"/tests/fuzz/corpus/*/; do fuzzers+=("$(basename "$dir")"); done
fi
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ is missing (apt-get install clang)" >&2; exit 2; }

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# -O1: the usual fuzzing trade of compile time against speed.
cmake -S "$root" -B "$build" -DSAS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${fuzzers[@]}"

artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
for fuzzer in "${fuzzers[@]}"; do
  mkdir -p "$work/$fuzzer"
  log="$artifacts/$fuzzer.log"
  if "$build/bin/$fuzzer" -max_total_time="$time_s" -timeout=20 -rss_limit_mb=2048 \
      -artifact_prefix="$artifacts/$fuzzer-" "$work/$fuzzer" "$root/tests/fuzz/corpus/$fuzzer" \
      >"$log" 2>&1; then
    echo "fuzz.sh: $fuzzer: no crash ($(grep -Eo 'Done [0-9]+ runs in [0-9]+ second' "$log" | tail -1 || true)s)"
  else
    echo "fuzz.sh: $fuzzer FAILED; log $log, reproducer $artifacts/$fuzzer-*" >&2
    tail -n 40 "$log" >&2
    status=1
  fi
done
exit "$status"
