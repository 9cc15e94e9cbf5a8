#!/bin/sh
# The paper's sweep (seed 000 §2.1.1 and §3.1): opening angle of the covering discs
# (mbd.open_l.scale, 50-70 deg = 0.8727-1.2217 rad) x forward speed (mbd.travel.scale,
# 0.75-1.47 m/s), a full factorial through `seedsim sweep`, then table.py for our table beside
# the paper's values and the trend checks. LEVELS=3 (default) gives the paper's 50/60/70 deg and
# 0.75/1.11/1.47 m/s (9 runs); LEVELS=2 the corners (4 runs). Run from the workspace root:
#   sh examples/covering-discs/sweep.sh [OUT_DIR]
set -e
EX=examples/covering-discs
OUT=${1:-out/covering-discs-sweep}
LEVELS=${LEVELS:-3}
JOBS=${JOBS:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
"$SEEDSIM" sweep "$EX/system.toml" --design full --levels "$LEVELS" \
  --factor mbd.open_l.scale=0.8726646259971648:1.2217304763960306 \
  --factor mbd.travel.scale=0.75:1.47 \
  --response seed1_dx='last(dem.tracked.seed1.dx)' \
  --response seed1_dy='last(dem.tracked.seed1.dy)' \
  --response seed2_dx='last(dem.tracked.seed2.dx)' \
  --response seed2_dy='last(dem.tracked.seed2.dy)' \
  --response heap='last(dem.zone.heap.mass)' \
  --out "$OUT" --jobs "$JOBS" --quiet
python3 "$EX/table.py" "$OUT"
