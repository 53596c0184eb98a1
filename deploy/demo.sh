#!/usr/bin/env bash
# Installs everything, builds and runs the demo on embedded defaults:
# the seed 000 manoeuvres of the default boat (Duarry Brio 620 + Suzuki DF140),
# printed as a table, with track plots under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake --preset release
cmake --build --preset release --parallel 2 --target coxswain-sim
mkdir -p out
for m in float accel cruise brake turn swell; do
  ./build/release/server/tools/coxswain-sim manoeuvre "$m" --csv "out/$m.csv" --plot "out/$m.png"
done
echo "demo: tracks and CSV in out/"
