#!/usr/bin/env bash
# The main job on the bundled default: installs what is missing (the build's and the service's
# packages only, install-deps.sh --demo), builds the service and the CLI
# (only those two targets: no tests, benchmarks or fuzzers), starts the roll advisor on the C11
# proxy (config/service/demo.pbtxt), waits for its ship model (the first run builds the C11
# hydrodynamic database into the sas cache), replays the bundled voyage
# (config/voyages/c11_head_sea_parametric.mcap: a head-sea storm that meets parametric-roll
# conditions; the officer acknowledges the alarm and alters course to put the sea on the beam)
# as fast as the service keeps up, on the replay's simulated clock, and prints what the bridge
# sees (`sas bridge --plain`: alerts as they rise and clear, the risk figures). Writes the last
# polar lookup as PNG into $SAS_DEMO_OUT (default build/demo). Exits when the voyage ends and
# prints where the time went. The bridge display is also served as a web page on
# http://127.0.0.1:8023/ ($SAS_DEMO_WEB_PORT); with SAS_DEMO_SCREENSHOT=1 headless Chromium saves
# it at the alarm and after the course change into $SAS_DEMO_OUT. Everything stays on this
# machine: DDS over shared memory only, domain 57 ($SAS_DEMO_DOMAIN), the page on loopback.
# Build directory: build/ ($SAS_BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SAS_BUILD_DIR:-$root/build}"
export SAS_BUILD_DIR="$build"

started=$SECONDS
"$root/tools/install-deps.sh" --demo
deps_s=$((SECONDS - started))
echo "== building the roll advisor and the sas CLI into $build"
"$root/tools/build.sh" roll_advisor sas >/dev/null
build_s=$((SECONDS - started - deps_s))

bin="$build/bin"
out="${SAS_DEMO_OUT:-$build/demo}"
mkdir -p "$out"
domain="${SAS_DEMO_DOMAIN:-57}"
voyage="$root/config/voyages/c11_head_sea_parametric.mcap"
log="$out/roll_advisor.log"

pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_all EXIT

echo "== roll advisor: C11 proxy, LC1; log in $log"
"$bin/roll_advisor" --config "$root/config/service/demo.pbtxt" --domain "$domain" --clock dds \
  > "$log" 2>&1 &
advisor=$!
pids+=("$advisor")

# The replay must not start before the ship model is ready: as fast as the service it would
# run ahead of a service that cannot evaluate yet, and the storm would pass unassessed.
model_started=$SECONDS
next_note_s=15
until grep -q "ship model: " "$log"; do
  if ! kill -0 "$advisor" 2>/dev/null; then
    echo "demo: the roll advisor stopped while preparing its ship model:" >&2
    cat "$log" >&2
    exit 1
  fi
  if ((SECONDS - model_started >= next_note_s)); then
    echo "== building the C11 hydrodynamic database into the sas cache (first run): ${next_note_s} s"
    next_note_s=$((next_note_s + 15))
  fi
  sleep 1
done
model_line="$(grep "ship model: " "$log" | head -1)"
echo "== ${model_line#*roll_advisor: }"
if [[ "$model_line" != *" ready, "* ]]; then
  echo "demo: no ship model, see $log" >&2
  exit 1
fi
model_s=$((SECONDS - model_started))

echo "== bridge display (plain): what the officer of the watch sees"
"$bin/sas" bridge --plain --domain "$domain" --transport shm \
  --export-polar "$out/polar_lookup.png" &
bridge=$!
pids+=("$bridge")

# The bridge display as a web page on this machine only (loopback), port $SAS_DEMO_WEB_PORT.
web_port="${SAS_DEMO_WEB_PORT:-8023}"
"$bin/sas" bridge --web --listen "127.0.0.1:$web_port" --domain "$domain" --transport shm \
  --clock dds > "$out/bridge_web.log" 2>&1 &
pids+=("$!")
for _ in $(seq 100); do grep -q "^bridge web: http" "$out/bridge_web.log" && break; sleep 0.1; done
grep -q "^bridge web: http" "$out/bridge_web.log" ||
  { echo "demo: the bridge web page did not start:" >&2; cat "$out/bridge_web.log" >&2; exit 1; }
web_url="$(sed -n 's/^bridge web: //p' "$out/bridge_web.log" | head -1)"
echo "== bridge display (web): $web_url (open it in a browser on this machine)"

# SAS_DEMO_SCREENSHOT=1: the replay pauses at the alarm (06:11:30, before the recorded
# acknowledgement) and after the course change (06:21, on 090), and headless Chromium saves the
# page each time into $out (bridge_web_alarm.png, bridge_web_course_change.png).
screenshot_pauses=()
if [[ "${SAS_DEMO_SCREENSHOT:-0}" == 1 ]]; then
  chromium="${SAS_CHROMIUM:-$(command -v chromium || true)}"
  [[ -x "$chromium" ]] || { echo "demo: SAS_DEMO_SCREENSHOT=1 needs Debian's chromium" \
    "(tools/install-deps.sh installs it)" >&2; exit 1; }
  screenshot_pauses=(--pause-at-s 690 --pause-at-s 1260)
fi
take_screenshots() {
  local replay_pid=$1 name pauses=0
  for name in alarm course_change; do
    pauses=$((pauses + 1))
    # The replay says on stderr when it pauses (once per pause).
    until [[ $(grep -c "paused" "$out/replay.err" 2>/dev/null) -ge $pauses ]]; do
      kill -0 "$replay_pid" 2>/dev/null || return 0
      sleep 0.2
    done
    sleep 2  # the page draws the last updates
    "$chromium" --headless=new --no-sandbox --disable-gpu --hide-scrollbars \
      --window-size=1400,1250 --timeout=3000 \
      --screenshot="$out/bridge_web_$name.png" "$web_url" >/dev/null 2>&1 ||
      echo "demo: chromium could not save $out/bridge_web_$name.png" >&2
    echo "== screenshot of the bridge page ($name): $out/bridge_web_$name.png"
    kill -USR1 "$replay_pid"
  done
}

echo "== replaying $(basename "$voyage") as fast as the service keeps up"
replay_started=$SECONDS
if [[ ${#screenshot_pauses[@]} -gt 0 ]]; then
  # Without --json: the replay then says on stderr when it pauses.
  "$bin/sas" replay "$voyage" --as-fast-as-service --domain "$domain" --transport shm \
    --service-timeout-s 600 "${screenshot_pauses[@]}" > "$out/replay.txt" 2> "$out/replay.err" &
  replay_pid=$!
  take_screenshots "$replay_pid"
  wait "$replay_pid"
  echo "{\"summary\": \"$(head -1 "$out/replay.txt")\"}" > "$out/replay.json"
else
  "$bin/sas" replay "$voyage" --as-fast-as-service --domain "$domain" --transport shm \
    --service-timeout-s 600 --json > "$out/replay.json"
fi
replay_s=$((SECONDS - replay_started))

# Let the bridge print the last risk and alerts, then stop it and the service.
sleep 2
kill -TERM "$bridge" 2>/dev/null || true
wait "$bridge" 2>/dev/null || true
stop_all
trap - EXIT
echo "== replay summary: $(cat "$out/replay.json")"
echo "== polar lookup written to $out/polar_lookup.png"
echo "== wall time: $((SECONDS - started)) s (packages ${deps_s} s, build ${build_s} s," \
  "ship model ${model_s} s, replay ${replay_s} s)"
