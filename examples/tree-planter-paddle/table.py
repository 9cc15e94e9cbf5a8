#!/usr/bin/env python3
"""Seed 004 Table 2 for our model beside the paper's, from a sweep made by sweep.sh.

Reads OUT/{sandy,clay}/results.csv (factors dem.soil.moisture [%], mbd.travel.speed [m/s]) and
each run's signals.csv; per run: peak |F| of the wheel (step-averaged soil force, N), mean |F|
over the samples after the wheel first touched the soil, and the force transferred to the
planting arm by the paper's Eqs. (1)-(4), F_a = F_r l_p D3 / (D1 l_a) (D1 = 180 mm, D3 = 220 mm,
l_a = 130 mm; l_p = 86.64 mm, not in the paper, back-solved from its Table 2 in CHECKS.md C4-1),
and the same peak and mean over the first EQUAL_TRAVEL m of travel (alike at both speeds),
against the 160 N gripper threshold. Prints a Markdown table with the paper's values
(/work/shared/data/seeds/004_T2_*.csv or SEED_DATA) and the relative differences, then the
trend directions the paper states. Writes the table as OUT_DIR/compare.csv (per soil, speed and
moisture; units in the headers; `_ours` beside `_paper`, an empty cell where the paper has no
value) for sweep.sh's plots. Usage: python3 table.py OUT_DIR
"""
import csv
import glob
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from compare_csv import write_csv  # noqa: E402  (examples/compare_csv.py, shared by the machines)

D1, D3, LA, LP = 0.18, 0.22, 0.13, 0.08664
GRIPPER = 160.0


def paper_table():
    base = os.environ.get("SEED_DATA", "/work/shared/data/seeds")
    rows = {}
    path = os.path.join(base, "004_T2_paddle_and_transferred_forces_sim.csv")
    if not os.path.exists(path):
        return rows
    for r in csv.DictReader(open(path)):
        soil = "sandy" if r["soil_type"].lower().startswith("sandy") else "clay"
        rows[(soil, float(r["working_speed_km_per_h"]), float(r["water_content_percent"]))] = (
            float(r["max_force_on_paddle_N"]),
            float(r["max_transferred_force_N"]),
        )
    return rows


# Travel [m] over which both speeds are compared alike: 1 km/h covers 0.243 m in the 0.9 s run.
EQUAL_TRAVEL = 0.24


def run_measures(signals, travel_limit=None):
    """Peak |F| and mean |F| after first contact [N], over travel <= travel_limit [m] if given."""
    rows = list(csv.DictReader(open(signals)))
    if travel_limit is not None:
        rows = [r for r in rows if float(r["mbd.travel.q"]) <= travel_limit]
    mags = [math.sqrt(sum(float(r[f"dem.wheel.force.{a}"]) ** 2 for a in "xyz")) for r in rows]
    touched = [m for m in mags if m > 0.0]
    start = mags.index(touched[0]) if touched else len(mags)
    in_soil = mags[start:]
    peak = max(mags) if mags else 0.0
    mean = sum(in_soil) / len(in_soil) if in_soil else 0.0
    return peak, mean, travel_limit


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/tree-planter-paddle-sweep"
    paper = paper_table()
    ours = {}
    for soil in ("sandy", "clay"):
        res = os.path.join(out, soil, "results.csv")
        if not os.path.exists(res):
            continue
        for r in csv.DictReader(open(res)):
            run = r["run"]
            m = float(r["dem.soil.moisture"])
            v = float(r["mbd.travel.speed"]) * 3.6
            found = glob.glob(os.path.join(out, soil, "runs", f"{int(run):03d}", "**", "signals.csv"), recursive=True)
            if not found:
                continue
            whole = run_measures(found[0])
            equal = run_measures(found[0], EQUAL_TRAVEL)
            ours[(soil, round(v, 3), round(m, 3))] = (whole[0], whole[1], equal[0], equal[1])
    print(f"| soil | speed [km/h] | moisture [%] | peak F ours [N] | paper max paddle force [N] | diff | mean F in soil [N] | peak / mean F over the first {EQUAL_TRAVEL} m [N] | F_a ours [N] | paper F_a [N] | diff | F_a > 160 N |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for key in sorted(ours, key=lambda k: (k[0] != "sandy", k[1], k[2])):
        soil, v, m = key
        peak, mean, peak_eq, mean_eq = ours[key]
        fa = peak * LP * D3 / (D1 * LA)
        p = paper.get((soil, v, m))
        rows.append([soil, v, m, peak, p[0] if p else None, mean, peak_eq, mean_eq, fa, p[1] if p else None])
        cols = [soil, f"{v:g}", f"{m:g}", f"{peak:.0f}"]
        if p:
            cols += [f"{p[0]:.0f}", f"{(peak - p[0]) / p[0]:+.0%}", f"{mean:.0f}", f"{peak_eq:.0f} / {mean_eq:.0f}", f"{fa:.0f}", f"{p[1]:.0f}", f"{(fa - p[1]) / p[1]:+.0%}"]
        else:
            cols += ["-", "-", f"{mean:.0f}", f"{peak_eq:.0f} / {mean_eq:.0f}", f"{fa:.0f}", "-", "-"]
        cols.append("yes" if fa > GRIPPER else "no")
        print("| " + " | ".join(cols) + " |")
    if os.path.isdir(out):
        write_csv(os.path.join(out, "compare.csv"),
                  ["soil", "speed [km/h]", "moisture [%]", "F_max_ours [N]", "F_max_paper [N]", "F_mean_ours [N]",
                   f"F_max_first_{EQUAL_TRAVEL}m_ours [N]", f"F_mean_first_{EQUAL_TRAVEL}m_ours [N]",
                   "F_transferred_ours [N]", "F_transferred_paper [N]"], rows)
    print()
    print(f"Trends the paper states (peak and mean |F| over the run, and over the first {EQUAL_TRAVEL} m of travel):")
    def check(label, lo, hi):
        if lo in ours and hi in ours:
            for i, name in enumerate(("peak", "mean", f"peak {EQUAL_TRAVEL} m", f"mean {EQUAL_TRAVEL} m")):
                a, b = ours[lo][i], ours[hi][i]
                print(f"- {label}, {name}: {a:.0f} -> {b:.0f} N: {'agrees' if b > a else 'DISAGREES'}")
    levels_m = sorted({k[2] for k in ours})
    levels_v = sorted({k[1] for k in ours})
    for soil in ("sandy", "clay"):
        for v in levels_v:
            check(f"{soil} {v:g} km/h, moisture {levels_m[0]:g} -> {levels_m[-1]:g} %", (soil, v, levels_m[0]), (soil, v, levels_m[-1]))
        for m in levels_m:
            check(f"{soil} {m:g} %, speed {levels_v[0]:g} -> {levels_v[-1]:g} km/h", (soil, levels_v[0], m), (soil, levels_v[-1], m))
    for v in levels_v:
        for m in levels_m:
            check(f"{v:g} km/h {m:g} %, clay -> sandy", ("clay", v, m), ("sandy", v, m))


if __name__ == "__main__":
    main()
