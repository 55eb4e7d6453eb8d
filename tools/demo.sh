#!/usr/bin/env bash
# The main job on the bundled default: installs what is missing, builds, starts the roll advisor
# on the C11 proxy (config/service/demo.pbtxt), replays the bundled voyage
# (config/voyages/c11_head_sea_parametric.mcap: a head-sea storm that meets parametric-roll
# conditions) as fast as the service keeps up, on the replay's simulated clock, and prints what
# the bridge sees (`sas bridge --plain`: alerts as they rise and clear, the risk figures). Writes
# the last polar lookup as PNG into $SAS_DEMO_OUT (default build/demo). Exits when the voyage
# ends. Everything stays on this machine: DDS over shared memory only, domain 57.
# The first run builds the C11 hydrodynamic database into the sas cache (~1-2 min).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"
"$root/tools/build.sh" >/dev/null

bin="$root/build/bin"
out="${SAS_DEMO_OUT:-$root/build/demo}"
mkdir -p "$out"
domain=57
voyage="$root/config/voyages/c11_head_sea_parametric.mcap"

pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_all EXIT

echo "== roll advisor: C11 proxy, LC1; log in $out/roll_advisor.log"
"$bin/roll_advisor" --config "$root/config/service/demo.pbtxt" --domain "$domain" --clock dds \
  > "$out/roll_advisor.log" 2>&1 &
pids+=($!)

echo "== bridge display (plain): what the officer of the watch sees"
"$bin/sas" bridge --plain --domain "$domain" --transport shm \
  --export-polar "$out/polar_lookup.png" &
bridge=$!
pids+=("$bridge")

echo "== replaying $(basename "$voyage") as fast as the service keeps up"
"$bin/sas" replay "$voyage" --as-fast-as-service --domain "$domain" --transport shm \
  --service-timeout-s 600 --json > "$out/replay.json"

# Let the bridge print the last risk and alerts, then stop it and the service.
sleep 2
kill -TERM "$bridge" 2>/dev/null || true
wait "$bridge" 2>/dev/null || true
stop_all
trap - EXIT
echo "== replay summary: $(cat "$out/replay.json")"
echo "== polar lookup written to $out/polar_lookup.png"
