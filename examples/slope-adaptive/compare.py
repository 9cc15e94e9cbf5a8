#!/usr/bin/env python3
"""Our slope-adaptive sweeps beside seed 002's values.

Usage: compare.py CCD_DIR [SLOPE_DIR]
  CCD_DIR    output of the CCD sweep (paper_sweep.sh), with results.csv
  SLOPE_DIR  output of the slope-rate sweep (paper_sweep.sh), with results.csv
Prints Table 3 (CVSC per design point, ours beside the paper's, relative difference) and the
CVSC / left-right asymmetry against the slope variation rate, and checks the stated trend
(asymmetry growing with the rate). Units: L_ky, L_kz in mm, delta in deg, forces in N.
Writes the tables as CCD_DIR/compare.csv and SLOPE_DIR/compare.csv (units in the headers;
`_ours` beside `_paper`; an empty cell where a value is missing, e.g. CVSC from a sweep
without the penetrometer) for paper_sweep.sh's plots.
"""
import csv
import math
import os
import sys
from pathlib import Path
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from compare_csv import write_csv  # noqa: E402  (examples/compare_csv.py, shared by the machines)

DATA = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "seeds"
if not DATA.is_dir():
    DATA = Path("/work/shared/data/seeds")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def asym(row):
    l, r = float(row["fl"]), float(row["fr"])
    return abs(l - r) / (0.5 * (l + r)) if l + r > 0 else float("nan")


def rel(ours, paper):
    return 100.0 * (ours - paper) / paper


def ccd(dir_):
    paper = read(DATA / "002_T3_design_results.csv")
    ours = read(Path(dir_) / "results.csv")
    print("Table 3 (CVSC at 0.05 m, %): ours beside seed 002")
    print("| run | L_ky | L_kz | delta | paper | ours | rel. diff | asym (mean F) |")
    print("|---|---|---|---|---|---|---|---|")
    used = set()
    rows = []
    for p in paper:
        want = (float(p["L_ky_mm_from_T2"]), float(p["L_kz_mm_from_T2"]), float(p["delta_deg_from_T2"]))
        best = None
        for k, o in enumerate(ours):
            if k in used:
                continue
            got = (125.0 + 1e3 * float(o["mbd.lky.scale"]), 240.0 + 1e3 * float(o["mbd.lkz_l.scale"]),
                   math.degrees(float(o["mbd.tilt_l.scale"])))
            # axial levels of a rotatable CCD: 99.8/150.2 mm etc. against the rounded Table 2
            if all(abs(a - b) < 0.6 for a, b in zip(got, want)):
                best = k
                break
        if best is None:
            rows.append([p["run"], *want, None, float(p["CVSC_percent"]), None, None, None])
            print(f"| {p['run']} | {want[0]:.0f} | {want[1]:.0f} | {want[2]:.0f} | {p['CVSC_percent']} | not run | | |")
            continue
        used.add(best)
        o = ours[best]
        c = float(o.get("cvsc", "nan"))
        rows.append([p["run"], *want, c, float(p["CVSC_percent"]), float(o["fl"]), float(o["fr"]), asym(o)])
        print(f"| {p['run']} | {want[0]:.0f} | {want[1]:.0f} | {want[2]:.0f} | {p['CVSC_percent']} | {c:.2f} "
              f"| {rel(c, float(p['CVSC_percent'])):+.0f} % | {asym(o):.3f} |")
    write_csv(Path(dir_) / "compare.csv",
              ["run", "L_ky [mm]", "L_kz [mm]", "delta [deg]", "CVSC_ours [%]", "CVSC_paper [%]",
               "F_L_mean_ours [N]", "F_R_mean_ours [N]", "asymmetry_ours [-]"], rows)


def slope(dir_):
    paper = {round(float(p["slope_variation_rate_rad_per_s"]), 3): float(p["CVSC_at_0.05m_depth_percent"])
             for p in read(DATA / "002_CVSC_vs_slope_rate_sim.csv")}
    ours = sorted(read(Path(dir_) / "results.csv"), key=lambda o: float(o["mbd.roll.scale"]))
    print("\nCVSC and left-right asymmetry against the slope variation rate (seed 002 §3.3)")
    print("| rate [rad/s] | paper CVSC | ours CVSC | rel. diff | F_L mean | F_R mean | asym (mean) | std F_L | std F_R | asym (std) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    a = []
    rows = []
    for o in ours:
        rate = float(o["mbd.roll.scale"])
        p = min(paper, key=lambda k: abs(k - rate))
        pc = paper[p] if abs(p - rate) < 0.002 else float("nan")
        c = float(o.get("cvsc", "nan"))
        sl, sr = float(o["sl"]), float(o["sr"])
        sa = abs(sl - sr) / (0.5 * (sl + sr))
        a.append((rate, asym(o)))
        rows.append([rate, float(o["fl"]), float(o["fr"]), sl, sr, asym(o), sa, c, pc])
        print(f"| {rate:.3f} | {pc} | {c:.2f} | {rel(c, pc):+.0f} % | {float(o['fl']):.1f} | {float(o['fr']):.1f} "
              f"| {asym(o):.3f} | {sl:.1f} | {sr:.1f} | {sa:.3f} |")
    write_csv(Path(dir_) / "compare.csv",
              ["slope rate [rad/s]", "F_L_mean_ours [N]", "F_R_mean_ours [N]", "F_L_std_ours [N]", "F_R_std_ours [N]",
               "asymmetry_mean_ours [-]", "asymmetry_std_ours [-]", "CVSC_ours [%]", "CVSC_paper [%]"], rows)
    grows = a[-1][1] > a[0][1]
    print(f"\ntrend (asymmetry of the mean force grows from {a[0][0]} to {a[-1][0]} rad/s): "
          f"{'agrees' if grows else 'DOES NOT agree'} ({a[0][1]:.3f} -> {a[-1][1]:.3f})")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if (Path(sys.argv[1]) / "results.csv").exists():
        ccd(sys.argv[1])
    if len(sys.argv) > 2:
        slope(sys.argv[2])
