#!/bin/sh
# Seed 002's two simulation series through `seedsim sweep`, then the side-by-side table.
#   1. Table 3: rotatable CCD over L_ky (110-140 mm), L_kz (228-252 mm), delta (12-18 deg),
#      axial ±1.682 (100/150 mm, 220/260 mm, 10/20 deg, seed 002 Table 2), 6 centre points:
#      20 runs. The slope rate of this series is not stated in seed 002; 0.175 rad/s (the
#      stated field maximum) is used.
#   2. §3.3: the slope variation rate 0, 0.0875, 0.175, 0.2625, 0.35 rad/s at the optimum.
# compare.py also writes OUT/ccd/compare.csv and OUT/slope/compare.csv, and the charts of them
# go to OUT/plots/*.png (see README.md). SKIP_SWEEP=1 redraws the tables and plots from an
# existing OUT.
# Usage: examples/slope-adaptive/paper_sweep.sh [EXAMPLE_DIR_OR_SYSTEM] [OUT] [JOBS]
set -e
SYS=${1:-examples/slope-adaptive}
OUT=${2:-out/slope-adaptive}
JOBS=${3:-1}
SEEDSIM=${SEEDSIM:-cargo run --release -q --}
RESP="--response fl=mean(dem.wheel_l.force.z,0.18,0.34) --response fr=mean(dem.wheel_r.force.z,0.18,0.34)
 --response sl=std(dem.wheel_l.force.z,0.18,0.34) --response sr=std(dem.wheel_r.force.z,0.18,0.34)
 --response cvsc=last(dem.penetrometer.cvsc)"
if [ "${SKIP_SWEEP:-0}" = 0 ]; then
$SEEDSIM sweep "$SYS" --design ccd --alpha rotatable --centre-points 6 \
  --factor mbd.lky.scale=-0.015:0.015 --factor mbd.lkz_l.scale=-0.012:0.012 \
  --factor mbd.tilt_l.scale=0.209440:0.314159 --set mbd.roll.scale=0.175 \
  $RESP --out "$OUT/ccd" --jobs "$JOBS" --quiet
$SEEDSIM sweep "$SYS" --design single --levels 5 --factor mbd.roll.scale=0:0.35 \
  $RESP --out "$OUT/slope" --jobs "$JOBS" --quiet
fi
python3 "$(dirname "$0")/compare.py" "$OUT/ccd" "$OUT/slope"
# Charts: the left/right compaction forces against the slope rate (seed 002 plots their
# histories only, Fig. 6: no numbers to put beside ours), CVSC ours beside the paper's.
P=$OUT/plots
S=$OUT/slope/compare.csv
chart() { $SEEDSIM plot "$@" > /dev/null; }
chart --csv "$S" --x "slope rate [rad/s]" --y "F_L_mean_ours [N],F_R_mean_ours [N]" \
  --ylabel "mean compaction force, 0.18-0.34 s [N]" --title "Left and right compaction force against slope rate" \
  --out "$P/force_vs_slope_rate.png"
chart --csv "$S" --x "slope rate [rad/s]" --y "F_L_std_ours [N],F_R_std_ours [N]" \
  --ylabel "std of compaction force, 0.18-0.34 s [N]" --title "Fluctuation of the compaction forces" \
  --out "$P/force_std_vs_slope_rate.png"
chart --csv "$S" --x "slope rate [rad/s]" --y "asymmetry_mean_ours [-],asymmetry_std_ours [-]" \
  --ylabel "left-right asymmetry |F_L - F_R| / mean [-]" --title "Left-right asymmetry against slope rate" \
  --out "$P/asymmetry_vs_slope_rate.png"
chart --csv "$S" --x "slope rate [rad/s]" --y "CVSC_ours [%],CVSC_paper [%]" \
  --ylabel "CVSC at 0.05 m [%]" --title "CVSC against slope rate (Section 3.3)" --out "$P/cvsc_vs_slope_rate.png"
chart --csv "$OUT/ccd/compare.csv" --x "run" --kind points --y "CVSC_ours [%],CVSC_paper [%]" \
  --ylabel "CVSC at 0.05 m [%]" --title "Table 3: CVSC per design point" --out "$P/ccd_cvsc.png"
echo "plots: $P/{force_vs_slope_rate,force_std_vs_slope_rate,asymmetry_vs_slope_rate,cvsc_vs_slope_rate,ccd_cvsc}.png"
