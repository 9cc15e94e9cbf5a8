#!/bin/sh
# The paper's sweep (seed 004 Table 2): soil (sandy: system.toml, clay: system-clay.toml) x
# moisture (dem.soil.moisture, 0-50 %) x working speed (mbd.travel.speed, 1-3 km/h = 0.2778-
# 0.8333 m/s), a full factorial through `seedsim sweep`, then table.py for our table beside the
# paper's. LEVELS=3 (default) gives the paper's moistures 0/25/50 % (and 1/2/3 km/h: the 2 km/h
# level is extra); LEVELS=2 the corners only. table.py also writes OUT_DIR/compare.csv, and the
# charts of it go to OUT_DIR/plots/*.png (see README.md). SKIP_SWEEP=1 redraws the table and
# plots from an existing OUT_DIR. Run from the workspace root:
#   sh examples/tree-planter-paddle/sweep.sh [OUT_DIR]
set -e
EX=examples/tree-planter-paddle
OUT=${1:-out/tree-planter-paddle-sweep}
LEVELS=${LEVELS:-3}
JOBS=${JOBS:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
if [ "${SKIP_SWEEP:-0}" = 0 ]; then
for soil in sandy clay; do
  if [ "$soil" = sandy ]; then sys=$EX/system.toml; else sys=$EX/system-clay.toml; fi
  "$SEEDSIM" sweep "$sys" --design full --levels "$LEVELS" \
    --factor dem.soil.moisture=0:50 --factor mbd.travel.speed=0.2777777777777778:0.8333333333333334 \
    --response F_peak='last(dem.wheel.force_peak)' \
    --response Fx_min='min(dem.wheel.force.x)' \
    --response F_mean_all='last(dem.wheel.force_mean)' \
    --out "$OUT/$soil" --jobs "$JOBS" --quiet
done
fi
python3 $EX/table.py "$OUT"
# Charts of compare.csv: ours beside Table 2 per soil and speed (the paper prints no mean force
# per case: Table 3's 304.17 N is the mean of its twelve maxima).
C=$OUT/compare.csv
P=$OUT/plots
chart() { "$SEEDSIM" plot --csv "$C" "$@" > /dev/null; }
chart --x "moisture [%]" --group "soil,speed [km/h]" --y "F_max_ours [N],F_max_paper [N]" \
  --ylabel "largest force on the paddle wheel [N]" --title "Max paddle force against moisture (Table 2)" \
  --out "$P/max_force.png"
chart --x "moisture [%]" --group "soil,speed [km/h]" --y "F_mean_ours [N]" \
  --ylabel "mean force on the paddle wheel in soil [N]" --title "Mean paddle force against moisture" \
  --out "$P/mean_force.png"
chart --x "moisture [%]" --group "soil,speed [km/h]" --y "F_transferred_ours [N],F_transferred_paper [N]" \
  --ylabel "force transferred to the planting arm [N]" --title "Transferred force against moisture (Table 2; gripper 160 N)" \
  --out "$P/transferred_force.png"
echo "plots: $P/{max_force,mean_force,transferred_force}.png"
