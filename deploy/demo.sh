#!/usr/bin/env bash
# The demo on embedded defaults: installs, builds, then
#  1. runs the seed 000 manoeuvres of the default boat (Duarry Brio 620 + Suzuki DF140)
#     and writes their track plots (PNG) and samples (CSV) to out/;
#  2. runs a 100 s networked exercise on this machine: coxswain-server with the seed 000
#     drills (deploy/scenarios/seed000_drills.json), two autopilot trainees in scored drills
#     (alice weaves the slalom round the port buoys, bob holds 20 kn up the corridor), and an
#     instructor who raises the wind and the swell live; prints the world and the scoreboard.
#     Meanwhile the web console is at http://127.0.0.1:8080/ (token demo-token) with the
#     scoreboard and the trainee results; the results are kept in out/results.sqlite.
# Environment: DEMO_PORT (default 7700), DEMO_WEB_PORT (8080), DEMO_SECONDS (default 100).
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
seconds=${DEMO_SECONDS:-100}
export COXSWAIN_TOKEN=${COXSWAIN_TOKEN:-demo-token}
"$bin/server/coxswain-server" --port "$port" --listen 127.0.0.1 \
  --web-port "$web_port" --scenario deploy/scenarios/seed000_drills.json \
  --results out/results.sqlite --log-level warn &
server=$!
echo "   web console: http://127.0.0.1:$web_port/ (instructor token: $COXSWAIN_TOKEN)"
echo "   trainee results: $(pwd)/out/results.sqlite"
trap 'kill $server $red $blue 2>/dev/null || true' EXIT
sleep 1
instr() { "$bin/client/coxswain-instructor" --host 127.0.0.1 --port "$port" "$@"; }
# Two scored drills: red the slalom, blue the 20 kn cruise; the autopilots pass the gates.
instr drill start slalom --boat red
instr drill start cruise --boat blue
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i alice -b red --speed 10 --arrive 6 \
  --autopilot 0,70:-20,100:0,130:-20,160:0,190:-20,220:0,250:-20,280:-20,330 > out/helm-red.log 2>&1 &
red=$!
"$bin/client/coxswain-helm" --host 127.0.0.1 --port "$port" -i bob -b blue --speed 20 \
  --autopilot 5,30:5,700 > out/helm-blue.log 2>&1 &
blue=$!
# The instructor raises the wind and the sea once the drills are done (a 24 kn crosswind
# would set the cruising boat onto the starboard buoys).
sleep $((seconds * 3 / 4))
echo "-- instructor: wind 24 kn from the north-west, sea state 3"
instr wind --speed 24 --from 315
instr swell --sea-state 3 --from 300
sleep $((seconds / 4))
echo "-- the world and the scoreboard the instructor sees:"
instr state
kill $red $blue 2>/dev/null || true
kill -INT $server
wait $server || true
trap - EXIT
echo "demo: manoeuvre plots and CSV in out/, helm logs in out/helm-*.log, trainee results in out/results.sqlite"
