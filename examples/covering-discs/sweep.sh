#!/bin/sh
# The paper's sweep (seed 000 §2.1.1 and §3.1): opening angle of the covering discs
# (mbd.open_l.scale, 50-70 deg = 0.8727-1.2217 rad) x forward speed (mbd.travel.scale,
# 0.75-1.47 m/s), a full factorial through `seedsim sweep`, then table.py for our table beside
# the paper's values and the trend checks. LEVELS=3 (default) gives the paper's 50/60/70 deg and
# 0.75/1.11/1.47 m/s (9 runs); LEVELS=2 the corners (4 runs). table.py also writes
# OUT_DIR/compare.csv, and the charts of it go to OUT_DIR/plots/*.png (see README.md).
# SKIP_SWEEP=1 redraws the table and plots from an existing OUT_DIR. Run from the workspace root:
#   sh examples/covering-discs/sweep.sh [OUT_DIR]
set -e
EX=examples/covering-discs
OUT=${1:-out/covering-discs-sweep}
LEVELS=${LEVELS:-3}
JOBS=${JOBS:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
if [ "${SKIP_SWEEP:-0}" = 0 ]; then
"$SEEDSIM" sweep "$EX/system.toml" --design full --levels "$LEVELS" \
  --factor mbd.open_l.scale=0.8726646259971648:1.2217304763960306 \
  --factor mbd.travel.scale=0.75:1.47 \
  --response seed1_dx='last(dem.tracked.seed1.dx)' \
  --response seed1_dy='last(dem.tracked.seed1.dy)' \
  --response seed2_dx='last(dem.tracked.seed2.dx)' \
  --response seed2_dy='last(dem.tracked.seed2.dy)' \
  --response heap='last(dem.zone.heap.mass)' \
  --out "$OUT" --jobs "$JOBS" --quiet
fi
python3 "$EX/table.py" "$OUT"
# Charts of compare.csv: ours per opening angle; the paper prints only the largest soil particle
# speed and the sowing depth range as numbers (its displacements are in figures only).
C=$OUT/compare.csv
P=$OUT/plots
chart() { "$SEEDSIM" plot --csv "$C" "$@" > /dev/null; }
chart --x "speed [m/s]" --group "opening angle [deg]" \
  --y "vertical_after_covering_ours [mm],horizontal_after_covering_ours [mm]" \
  --ylabel "seed displacement after covering [mm]" --title "Seed displacement after covering (Fig. 14)" \
  --out "$P/displacement_vs_speed.png"
chart --x "opening angle [deg]" --group "speed [m/s]" \
  --y "vertical_after_covering_ours [mm],horizontal_after_covering_ours [mm]" \
  --ylabel "seed displacement after covering [mm]" --title "Seed displacement after covering (Fig. 15)" \
  --out "$P/displacement_vs_angle.png"
chart --x "speed [m/s]" --group "opening angle [deg]" \
  --y "vertical_change_by_compaction_ours [mm],horizontal_change_by_compaction_ours [mm]" \
  --ylabel "change of seed displacement by compaction [mm]" --title "Change by compaction (Fig. 17)" \
  --out "$P/compaction_vs_speed.png"
chart --x "speed [m/s]" --kind points \
  --y "sowing_depth_ours [mm],sowing_depth_paper_min [mm],sowing_depth_paper_max [mm]" \
  --ylabel "sowing depth [mm]" --title "Sowing depth after compaction (Fig. 8: 30-50 mm)" \
  --out "$P/sowing_depth.png"
chart --x "speed [m/s]" --group "opening angle [deg]" \
  --y "max_soil_speed_ours [m/s],max_soil_speed_paper [m/s]" \
  --ylabel "largest soil particle speed [m/s]" --title "Largest soil particle speed (Section 3.1)" \
  --out "$P/max_soil_speed.png"
echo "plots: $P/{displacement_vs_speed,displacement_vs_angle,compaction_vs_speed,sowing_depth,max_soil_speed}.png"
