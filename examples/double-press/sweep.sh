#!/bin/sh
# Seed 001's three series through `seedsim sweep` (factors and levels from
# ../shared/data/seeds/001_T5_CCD_levels.csv, 001_T8_BBD_levels.csv, 001_T12_field_results.csv),
# then table.py for our tables beside the paper's. Run from the workspace root:
#   sh examples/double-press/sweep.sh [OUT_DIR] [JOBS]
#   1. ccd:   Table 5/6, seeding depth B over protrusion height H (27.5-32.5 mm at coded +-1) and
#             forward speed V (2.38-6.62 km/h at +-1), axial +-1.414 (26.5/33.5 mm, 1.5/7.5 km/h),
#             rear press roller working; L 55 mm, N 350 r/min (the CCD's L and N are not stated).
#   2. bbd:   Table 8/9, covering mass M and its CV over working depth L (40-60 mm), blade speed N
#             (250-350 r/min) and V (1.5-7.5 km/h), rear press roller raised (seed 001 §2.4:
#             the covering model has none), H 29 mm.
#   3. field: Table 12, V = 1.5, 3, 4.5, 6, 7.5 km/h at H 29 mm, L 55 mm, N 353 r/min, rear press
#             roller working (depth and qualified rate with it, covering mass in the same run:
#             the zones are columns over the furrow that the roller's compaction leaves, see README).
# One centre point each (the paper has 5 and 5: our runs are deterministic, replicates repeat
# the same bits). Each run stops at 0.2 s + 1.35 m / V (--stop-travel, as effects.toml's [stop]:
# the rear roller passed the measured row 0.1 s before, so thrown seeds and soil have landed, and
# the grooving roller has not reached the bin's end): 3.44 s at 1.5 km/h, 1.28 s at 4.5 km/h,
# 0.85 s at 7.5 km/h. SERIES="field ccd" runs only those series (default: ccd bbd field).
# table.py also writes OUT_DIR/compare-{ccd,bbd,field}.csv, and the charts of them go to
# OUT_DIR/plots/*.png (see README.md). SKIP_SWEEP=1 redraws the tables and plots from an
# existing OUT_DIR.
set -e
EX=examples/double-press
SYS=$EX/system.toml
OUT=${1:-out/double-press-sweep}
JOBS=${2:-1}
SEEDSIM=${SEEDSIM:-target/release/seedsim}
SERIES=${SERIES:-ccd bbd field}
STOP="--stop-travel mbd.travel.speed:1.35:0.2"
KMH=0.2777777777777778
RESP="--response B=last(dem.tracked.depth_mean) --response Q=last(dem.tracked.qualified)
 --response M=last(dem.zones.mass_mean) --response CV=last(dem.zones.mass_cv)"
# km/h -> m/s, r/min -> rad/s, mm -> m (L as depth.scale = L - 50 mm)
V238=$(python3 -c "print(2.38*$KMH)"); V662=$(python3 -c "print(6.62*$KMH)")
V15=$(python3 -c "print(1.5*$KMH)"); V75=$(python3 -c "print(7.5*$KMH)")
N250=$(python3 -c "import math; print(250*math.pi/30)"); N350=$(python3 -c "import math; print(350*math.pi/30)")
N353=$(python3 -c "import math; print(353*math.pi/30)")
if [ "${SKIP_SWEEP:-0}" = 0 ]; then
for S in $SERIES; do case $S in
ccd)
$SEEDSIM sweep "$SYS" --design ccd --alpha 1.414 --centre-points 1 \
  --factor dem.groover.shape.protrusion_height=0.0275:0.0325 --factor mbd.travel.speed=$V238:$V662 \
  --set mbd.lift.scale=0 --set mbd.depth.scale=0.005 --set mbd.spin.speed=$N350 \
  $STOP $RESP --out "$OUT/ccd" --jobs "$JOBS" --quiet ;;
bbd)
$SEEDSIM sweep "$SYS" --design bbd --centre-points 1 \
  --factor mbd.depth.scale=-0.01:0.01 --factor mbd.spin.speed=$N250:$N350 --factor mbd.travel.speed=$V15:$V75 \
  --set mbd.lift.scale=0.2 --set dem.groover.shape.protrusion_height=0.029 \
  $STOP $RESP --out "$OUT/bbd" --jobs "$JOBS" --quiet ;;
field)
$SEEDSIM sweep "$SYS" --design single --levels 5 --factor mbd.travel.speed=$V15:$V75 \
  --set mbd.lift.scale=0 --set mbd.depth.scale=0.005 --set mbd.spin.speed=$N353 \
  --set dem.groover.shape.protrusion_height=0.029 \
  $STOP $RESP --out "$OUT/field" --jobs "$JOBS" --quiet ;;
*) echo "sweep.sh: unknown series '$S' (ccd, bbd or field)" >&2; exit 2 ;;
esac; done
fi
python3 $EX/table.py "$OUT"
# Charts: ours beside the paper's (Tables 6 and 9) and the field's (Table 12).
P=$OUT/plots
chart() { $SEEDSIM plot "$@" > /dev/null; }
F=$OUT/compare-field.csv
chart --csv "$F" --x "V [km/h]" --y "B_ours [mm],B_field [mm]" --ylabel "seeding depth B [mm]" \
  --title "Table 12: seeding depth against speed" --out "$P/field_depth.png"
chart --csv "$F" --x "V [km/h]" --y "Q_ours [%],Q_field [%]" --ylabel "qualified rate (25 +- 5 mm) [%]" \
  --title "Table 12: qualified rate against speed" --out "$P/field_qualified.png"
chart --csv "$F" --x "V [km/h]" --y "M_ours [g],M_field [g]" --ylabel "covering mass M [g]" \
  --title "Table 12: covering mass against speed" --out "$P/field_mass.png"
chart --csv "$F" --x "V [km/h]" --y "CV_ours [%],CV_field [%]" --ylabel "CV of covering mass [%]" \
  --title "Table 12: CV of covering mass against speed" --out "$P/field_cv.png"
C=$OUT/compare-ccd.csv
chart --csv "$C" --x "H [mm]" --group "V [km/h]" --y "B_ours [mm],B_paper [mm]" --ylabel "seeding depth B [mm]" \
  --title "Table 6: seeding depth against H" --out "$P/ccd_depth_vs_H.png"
chart --csv "$C" --x "V [km/h]" --group "H [mm]" --y "B_ours [mm],B_paper [mm]" --ylabel "seeding depth B [mm]" \
  --title "Table 6: seeding depth against V" --out "$P/ccd_depth_vs_V.png"
B=$OUT/compare-bbd.csv
chart --csv "$B" --x "V [km/h]" --group "L [mm],N [r/min]" --y "M_ours [g],M_paper [g]" --ylabel "covering mass M [g]" \
  --title "Table 9: covering mass against V" --out "$P/bbd_mass_vs_V.png"
chart --csv "$B" --x "V [km/h]" --group "L [mm],N [r/min]" --y "CV_ours [%],CV_paper [%]" --ylabel "CV of covering mass [%]" \
  --title "Table 9: CV of covering mass against V" --out "$P/bbd_cv_vs_V.png"
echo "plots: $P/{field_depth,field_qualified,field_mass,field_cv,ccd_depth_vs_H,ccd_depth_vs_V,bbd_mass_vs_V,bbd_cv_vs_V}.png"
