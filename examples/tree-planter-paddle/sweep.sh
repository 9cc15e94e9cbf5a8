#!/bin/sh
# The paper's sweep (seed 004 Table 2): soil (sandy: system.toml, clay: system-clay.toml) x
# moisture (dem.soil.moisture, 0-50 %) x working speed (mbd.travel.speed, 1-3 km/h = 0.2778-
# 0.8333 m/s), a full factorial through `seedsim sweep`, then table.py for our table beside the
# paper's. LEVELS=3 (default) gives the paper's moistures 0/25/50 % (and 1/2/3 km/h: the 2 km/h
# level is extra); LEVELS=2 the corners only. Run from the workspace root:
#   sh examples/tree-planter-paddle/sweep.sh [OUT_DIR]
set -e
EX=examples/tree-planter-paddle
OUT=${1:-out/tree-planter-paddle-sweep}
LEVELS=${LEVELS:-3}
JOBS=${JOBS:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
for soil in sandy clay; do
  if [ "$soil" = sandy ]; then sys=$EX/system.toml; else sys=$EX/system-clay.toml; fi
  "$SEEDSIM" sweep "$sys" --design full --levels "$LEVELS" \
    --factor dem.soil.moisture=0:50 --factor mbd.travel.speed=0.2777777777777778:0.8333333333333334 \
    --response F_peak='last(dem.wheel.force_peak)' \
    --response Fx_min='min(dem.wheel.force.x)' \
    --response F_mean_all='last(dem.wheel.force_mean)' \
    --out "$OUT/$soil" --jobs "$JOBS" --quiet
done
python3 $EX/table.py "$OUT"
