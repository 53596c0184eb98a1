#!/usr/bin/env bash
# The demo on embedded defaults: installs, builds, then
#  1. runs the seed 000 manoeuvres of the default boat (Duarry Brio 620 + Suzuki DF140)
#     and writes their track plots (PNG) and samples (CSV) to out/;
#  2. runs a 40 s networked exercise on this machine: coxswain-server with two boats and a
#     ferry, two autopilot trainees on the seed 000 corridor, and an instructor who raises
#     the wind and the swell live; prints the world the instructor sees. Meanwhile the web
#     console is at http://127.0.0.1:8080/ (token demo-token) to watch or change it live.
#     The server records the exercise (out/recordings/);
#  3. makes its debrief with coxswain-debrief: red's chase-camera MP4 with the HUD, track
#     and telemetry plots, CSV and summary in out/debrief/.
# Environment: DEMO_PORT (default 7700), DEMO_WEB_PORT (8080), DEMO_SECONDS (default 40).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake --preset release
cmake --build --preset release --parallel 2 \
  --target coxswain-sim coxswain-server coxswain-helm coxswain-instructor coxswain_console
bin=build/release
mkdir -p out

echo "== 1. manoeuvres (plots and CSV in out/)"
for m in float accel cruise brake turn swell; do
  "$bin/server/tools/coxswain-sim" manoeuvre "$m" --csv "out/$m.csv" --plot "out/$m.png"
done

echo "== 2. networked exercise"
port=${DEMO_PORT:-7700}
web_port=${DEMO_WEB_PORT:-8080}
seconds=${DEMO_SECONDS:-40}
export COXSWAIN_TOKEN=${COXSWAIN_TOKEN:-demo-token}
"$bin/server/coxswain-server" --port "$port" --listen 127.0.0.1 \
  --web-port "$web_port" --scenario deploy/scenarios/two_boats.json --log-level warn \
  --recordings-dir out/recordings --record &
server=$!
echo "   web console: http://127.0.0.1:$web_port/ (instructor token: $COXSWAIN_TOKEN)"
trap 'kill $server $red $blue 2>/dev/null || true' EXIT
sleep 1
instr() { "$bin/client/coxswain-instructor" --host 127.0.0.1 --port "$port" "$@"; }
# Two trainees run the corridor on autopilot (two lines of buoys 20 m apart).
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i alice -b red \
  --autopilot 0,150:-10,300:0,450 --speed 20 --loop > out/helm-red.log 2>&1 &
red=$!
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i bob -b blue \
  --autopilot 20,150:30,300:20,450 --speed 15 --loop > out/helm-blue.log 2>&1 &
blue=$!
sleep $((seconds / 2))
echo "-- instructor: wind 24 kn from the north-west, sea state 3"
instr wind --speed 24 --from 315
instr swell --sea-state 3 --from 300
sleep $((seconds / 2))
echo "-- the world the instructor sees:"
instr state
kill $red $blue 2>/dev/null || true
kill -INT $server
wait $server || true
trap - EXIT
echo "== 3. debrief of the recording (red, chase camera; docs/debrief.md)"
rec=$(ls -t out/recordings/*.coxrec | head -1)
"$bin/client/coxswain-debrief" "$rec" --boat red --camera chase --out out/debrief
echo "demo: manoeuvre plots and CSV in out/, helm logs in out/helm-*.log, the recording in"
echo "      out/recordings/, its debrief video, plots, CSV and summary in out/debrief/"
