#!/bin/sh
# The paper's sweeps (seed 003): soil (sandy: system.toml, sandy loam: system-loam.toml) x water
# content (dem.soil.moisture: 1, 6, 12, 18 %, Tables 1-2 and Sections 3.2-3.5), and Table 4's
# traction wheel speeds (mbd.axle_l.speed: 4.44, 3.72, 2.81, 2.51 rad/s, with the compensation
# input at 11.50 rad/s; 3.2 rad/s is the water-content sweep's run) on sandy loam at 12 % (the
# field's 11.7-13.6 %; the paper does not say which soil Table 4 used), each through
# `seedsim sweep --design full --levels 2` (its levels are evenly spaced, so the four water
# contents are two sweeps, 1:18 and 6:12), then table.py for our tables beside the paper's.
# RATIO=0 skips Table 4. table.py also writes OUT_DIR/compare-entry.csv and compare-speed.csv,
# and the charts of them go to OUT_DIR/plots/*.png (see README.md). SKIP_SWEEP=1 redraws the
# tables and plots from an existing OUT_DIR. Run from the workspace root:
#   sh examples/cavity-planter/sweep.sh [OUT_DIR]
set -e
EX=examples/cavity-planter
OUT=${1:-out/cavity-planter-sweep}
JOBS=${JOBS:-1}
RATIO=${RATIO:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
RESP="--response Fz_max_l=max(dem.former_l.force.z) --response Fz_max_r=max(dem.former_r.force.z) --response travel=last(mbd.travel.q)"
if [ "${SKIP_SWEEP:-0}" = 0 ]; then
for soil in sandy loam; do
  if [ "$soil" = sandy ]; then sys=$EX/system.toml; else sys=$EX/system-loam.toml; fi
  for range in 1:18 6:12; do
    "$SEEDSIM" sweep "$sys" --design full --levels 2 --factor dem.soil.moisture=$range \
      $RESP --out "$OUT/$soil/wc-$(echo $range | tr : -)" --jobs "$JOBS" --quiet
  done
done
if [ "$RATIO" != 0 ]; then
  for range in 2.51:4.44 2.81:3.72; do
    "$SEEDSIM" sweep $EX/system-loam.toml --design full --levels 2 --factor mbd.axle_l.speed=$range \
      --set dem.soil.moisture=12 $RESP --out "$OUT/ratio/w-$(echo $range | tr : -)" --jobs "$JOBS" --quiet
  done
fi
fi
python3 $EX/table.py "$OUT"
# Charts: ours beside the paper's (Figs. 12-13 for the entry resistance, Fig. 7 for the speed).
P=$OUT/plots
chart() { "$SEEDSIM" plot "$@" > /dev/null; }
E=$OUT/compare-entry.csv
chart --csv "$E" --x "water content [%]" --group soil \
  --y "entry_resistance_left_ours [N],entry_resistance_left_paper [N]" --ylabel "entry resistance, left former [N]" \
  --title "Entry resistance of the left cavity former (Figs. 12a, 13a)" --out "$P/entry_resistance_left.png"
chart --csv "$E" --x "water content [%]" --group soil \
  --y "entry_resistance_right_ours [N],entry_resistance_right_paper [N]" --ylabel "entry resistance, right former [N]" \
  --title "Entry resistance of the right cavity former (Figs. 12b, 13b)" --out "$P/entry_resistance_right.png"
S=$OUT/compare-speed.csv
chart --csv "$S" --x "water content [%]" --group soil --y "speed_ours [mm/s],speed_paper [mm/s]" \
  --ylabel "mean forward speed [mm/s]" --title "Mean speed of the planter (Fig. 7)" --out "$P/speed.png"
chart --csv "$S" --x "water content [%]" --group soil --y "slip_ours [-]" \
  --ylabel "traction wheel slip [-]" --title "Traction wheel slip" --out "$P/slip.png"
echo "plots: $P/{entry_resistance_left,entry_resistance_right,speed,slip}.png"
