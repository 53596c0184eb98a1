#!/usr/bin/env bash
# The demo on embedded defaults: installs, builds, then
#  1. runs the seed 000 manoeuvres of the default boat (Duarry Brio 620 + Suzuki DF140)
#     and writes their track plots (PNG) and samples (CSV) to out/;
#  2. runs a networked exercise on this machine until Ctrl-C (or DEMO_SECONDS): coxswain-server
#     with the seed 000 drills (deploy/scenarios/seed000_drills.json), two autopilot trainees
#     in scored drills (alice weaves the slalom round the port buoys, bob holds 20 kn up the
#     corridor), a visual channel on red (chase camera, its video live in the console), and an
#     instructor who raises the wind and the swell after 75 s. The web console is at
#     http://127.0.0.1:8080/ (token demo-token), printed last, with the scoreboard, the video
#     and the trainee results; the results are kept in out/results.sqlite and the exercise is
#     recorded (out/recordings/);
#  3. on Ctrl-C (or after DEMO_SECONDS) prints the world and the scoreboard, stops, and makes
#     the debrief of red's slalom with coxswain-debrief: a chase-camera MP4 with the HUD,
#     track and telemetry plots, CSV and summary in out/debrief/.
# Environment: DEMO_PORT (default 7700), DEMO_WEB_PORT (8080), DEMO_SECONDS (default: until
# Ctrl-C); for the tests (tests/deploy): DEMO_SKIP_BUILD=1 (no install, no build: the programs
# in DEMO_BIN, default build/release, are used as they are), DEMO_SKIP_MANOEUVRES=1 (no step 1),
# DEMO_OUT (default out).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${DEMO_SKIP_BUILD:-0} != 1 ]]; then
  bash deploy/install-deps.sh
  cmake --preset release
  cmake --build --preset release --parallel 2 \
    --target coxswain-sim coxswain-server coxswain-helm coxswain-instructor coxswain-debrief \
    coxswain-channel coxswain_console
fi
bin=${DEMO_BIN:-build/release}
out=${DEMO_OUT:-out}
mkdir -p "$out"

if [[ ${DEMO_SKIP_MANOEUVRES:-0} != 1 ]]; then
  echo "== 1. manoeuvres (plots and CSV in $out/)"
  for m in float accel cruise brake turn swell; do
    "$bin/server/tools/coxswain-sim" manoeuvre "$m" --csv "$out/$m.csv" --plot "$out/$m.png"
  done
fi

echo "== 2. networked exercise"
port=${DEMO_PORT:-7700}
web_port=${DEMO_WEB_PORT:-8080}
seconds=${DEMO_SECONDS:-0}
export COXSWAIN_TOKEN=${COXSWAIN_TOKEN:-demo-token}
ready=$out/server.ready
rm -f "$ready"
"$bin/server/coxswain-server" --port "$port" --listen 127.0.0.1 \
  --web-port "$web_port" --scenario deploy/scenarios/seed000_drills.json \
  --results "$out/results.sqlite" --recordings-dir "$out/recordings" --record \
  --ready-file "$ready" --log-level warn &
server=$!
red=
blue=
channel=
trap 'kill $server $red $blue $channel 2>/dev/null || true' EXIT
# Go on only once this server has bound both ports: with a port taken it exits, and the
# helms must not steer boats on whatever server holds it.
for _ in $(seq 1 300); do
  [[ -s $ready ]] && break
  if ! kill -0 "$server" 2>/dev/null; then
    echo "demo: coxswain-server did not start (is port $port or $web_port taken? set DEMO_PORT" >&2
    echo "      and DEMO_WEB_PORT to free ports); its messages are above" >&2
    exit 1
  fi
  sleep 0.1
done
[[ -s $ready ]] || { echo "demo: coxswain-server did not report ready within 30 s" >&2; exit 1; }
instr() { "$bin/client/coxswain-instructor" --host 127.0.0.1 --port "$port" "$@"; }
# Two scored drills: red the slalom, blue the 20 kn cruise; the autopilots pass the gates.
instr drill start slalom --boat red
instr drill start cruise --boat blue
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i alice -b red --speed 10 --arrive 6 \
  --autopilot 0,70:-20,100:0,130:-20,160:0,190:-20,220:0,250:-20,280:-20,330 > "$out/helm-red.log" 2>&1 &
red=$!
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i bob -b blue --speed 20 \
  --autopilot 5,30:5,700 > "$out/helm-blue.log" 2>&1 &
blue=$!
# One visual channel on red (boat 1, the scenario's first boat on this fresh server): its
# video is live in the console's Video panel (a 15 fps preview) and at its full rate on
# red's screen page (/screen/red-chase); red's instruments are at /helm/red.
"$bin/client/coxswain-channel" --server "127.0.0.1:$port" --boat 1 --camera chase --size 640x360 \
  --name red-chase > "$out/channel-red.log" 2>&1 &
channel=$!
cat <<MSG

==================================================================================
  coxswain demo is running. Open the instructor console:

      http://127.0.0.1:$web_port/        instructor token: $COXSWAIN_TOKEN

  The trainee's station (docs/screens.md): red's chase view and red's helm instruments

      http://127.0.0.1:$web_port/screen/red-chase    http://127.0.0.1:$web_port/helm/red

  Trainee results: $(cd "$out" && pwd)/results.sqlite   Recording: $(cd "$out" && pwd)/recordings/
  $( ((seconds > 0)) && echo "Stops by itself after $seconds s." || echo "Ctrl-C stops it and makes the debrief video." )
==================================================================================

MSG
# The instructor raises the wind and the sea once the drills are done (a 24 kn crosswind
# would set the cruising boat onto the starboard buoys); Ctrl-C ends the exercise.
stopped=0
trap 'stopped=1' INT
raise_at=75
((seconds > 0 && seconds * 3 / 4 < raise_at)) && raise_at=$((seconds * 3 / 4))
t=0
while ((stopped == 0)) && { ((seconds == 0)) || ((t < seconds)); }; do
  sleep 1 || true
  t=$((t + 1))
  if ((t == raise_at)); then
    echo "-- instructor: wind 24 kn from the north-west, sea state 3"
    instr wind --speed 24 --from 315
    instr swell --sea-state 3 --from 300
  fi
done
trap - INT
echo "-- the world and the scoreboard the instructor sees:"
instr state
kill $red $blue $channel 2>/dev/null || true
kill -INT $server
wait $server || true
trap - EXIT
echo "== 3. debrief of red's slalom (chase camera, up to the first 60 s; docs/debrief.md)"
rec=$(ls -t "$out"/recordings/*.coxrec | head -1)
# The slalom is the first minute; a shorter run is debriefed whole.
span=()
((t > 65)) && span=(--to 60)
"$bin/client/coxswain-debrief" "$rec" --boat red --camera chase "${span[@]}" --out "$out/debrief"
echo "demo: manoeuvre plots and CSV in $out/, helm logs in $out/helm-*.log, trainee results in"
echo "      $out/results.sqlite, the recording in $out/recordings/, its debrief video, plots,"
echo "      CSV and summary in $out/debrief/"
