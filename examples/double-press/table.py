#!/usr/bin/env python3
"""Seed 001's Tables 6, 9 and 12 for our double-press model beside the paper's, from the sweeps
made by sweep.sh, and the trend directions the paper states.

Reads OUT/{ccd,bbd,field}/results.csv (factors dem.groover.shape.protrusion_height [m],
mbd.travel.speed [m/s], mbd.depth.scale [m] = L - 50 mm, mbd.spin.speed [rad/s]; responses
B = mean seed depth [m], Q = qualified rate [%], M = mean covering mass per zone [kg], CV [%])
and the paper's CSVs (/work/shared/data/seeds or SEED_DATA). Prints Markdown tables: our value,
the paper's, the relative difference, and '>30 %' where it exceeds 30 % (README.md says why). Writes the
three tables as OUT_DIR/compare-ccd.csv, compare-bbd.csv and compare-field.csv (units in the
headers; `_ours` beside `_paper`, or `_field` for Table 12's field values; an empty cell where
a value is missing) for sweep.sh's plots.
Usage: python3 table.py OUT_DIR
"""
import csv
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from compare_csv import write_csv  # noqa: E402  (examples/compare_csv.py, shared by the machines)

KMH = 3.6
DATA = os.environ.get("SEED_DATA", "/work/shared/data/seeds")


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def rel(ours, paper):
    if paper == 0 or not math.isfinite(ours):
        return "-"
    d = (ours - paper) / paper
    return f"{d:+.0%}" + (" >30 %" if abs(d) > 0.30 else "")


def fnum(r, k):
    try:
        return float(r[k])
    except (KeyError, ValueError):
        return float("nan")


def ours_rows(out, name):
    rows = []
    for r in read(os.path.join(out, name, "results.csv")):
        rows.append({
            "H": 1e3 * fnum(r, "dem.groover.shape.protrusion_height") if "dem.groover.shape.protrusion_height" in r else 29.0,
            "V": KMH * fnum(r, "mbd.travel.speed"),
            "L": 50.0 + 1e3 * fnum(r, "mbd.depth.scale") if "mbd.depth.scale" in r else 55.0,
            "N": 30.0 / math.pi * fnum(r, "mbd.spin.speed") if "mbd.spin.speed" in r else float("nan"),
            "B": 1e3 * fnum(r, "B"), "Q": fnum(r, "Q"), "M": 1e3 * fnum(r, "M"), "CV": fnum(r, "CV"),
        })
    return rows


def near(a, b, tol):
    return abs(a - b) <= tol


def find(rows, **want):
    tol = {"H": 0.2, "V": 0.05, "L": 0.5, "N": 2.0}
    for r in rows:
        if all(near(r[k], v, tol[k]) for k, v in want.items()):
            return r
    return None


def trend(label, pairs, key):
    """pairs: (lo, hi) rows; the paper says `key` rises from lo to hi."""
    for lo, hi, what in pairs:
        if lo and hi:
            ok = hi[key] > lo[key]
            print(f"- {label} {what}: {lo[key]:.2f} -> {hi[key]:.2f}: {'agrees' if ok else 'DISAGREES'}")


def get(o, k):
    return o[k] if o else None


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/double-press-sweep"
    ccd, bbd, field = (ours_rows(out, n) for n in ("ccd", "bbd", "field"))
    missing = [n for n, rows in (("ccd", ccd), ("bbd", bbd), ("field", field)) if not rows]
    if missing:
        print(f"(no results yet for: {', '.join(missing)}: no {out}/<series>/results.csv or no complete run; "
              "their rows show '-')\n")

    print("## Table 6 (CCD): seeding depth B [mm], ours beside seed 001's")
    print("| run | H [mm] | V [km/h] | paper B | ours B | diff | ours Q [%] |")
    print("|---|---|---|---|---|---|---|")
    seen = set()
    rows_ccd, rows_bbd, rows_field = [], [], []
    for p in read(os.path.join(DATA, "001_T6_CCD_design_results.csv")):
        h, v, b = float(p["protrusion_height_H_mm"]), float(p["forward_speed_V_km_per_h"]), float(p["seeding_depth_B_mm"])
        o = find(ccd, H=h, V=v)
        rep = (h, v) in seen
        seen.add((h, v))
        rows_ccd.append([p["run"], h, v, get(o, "B"), b, get(o, "Q")])
        if o:
            print(f"| {p['run']} | {h:g} | {v:g} | {b:g} | {o['B']:.1f}{' (same run)' if rep else ''} | {rel(o['B'], b)} | {o['Q']:.0f} |")
        else:
            print(f"| {p['run']} | {h:g} | {v:g} | {b:g} | - | - | - |")

    print("\n## Table 9 (BBD): covering mass M [g per zone] and CV [%], ours beside seed 001's")
    print("| run | L [mm] | N [r/min] | V [km/h] | paper M | ours M | diff | paper CV | ours CV | diff |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for p in read(os.path.join(DATA, "001_T9_BBD_design_results.csv")):
        l, n, v = float(p["working_depth_L_mm"]), float(p["rotational_speed_N_r_per_min"]), float(p["forward_speed_V_km_per_h"])
        m, cv = float(p["covering_soil_mass_M_g"]), float(p["coefficient_of_variation_CV_percent"])
        o = find(bbd, L=l, N=n, V=v)
        rows_bbd.append([p["run"], l, n, v, get(o, "M"), m, get(o, "CV"), cv])
        if o:
            print(f"| {p['run']} | {l:g} | {n:g} | {v:g} | {m:g} | {o['M']:.1f} | {rel(o['M'], m)} | {cv:g} | {o['CV']:.1f} | {rel(o['CV'], cv)} |")
        else:
            print(f"| {p['run']} | {l:g} | {n:g} | {v:g} | {m:g} | - | - | {cv:g} | - | - |")

    print("\n## Table 12 (field, H 29 mm, L 55 mm, N 353 r/min): ours beside the field's")
    print("| V [km/h] | field B [mm] | ours B | diff | field Q [%] | ours Q | field M [g] | ours M | diff | field CV [%] | ours CV | diff |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for p in read(os.path.join(DATA, "001_T12_field_results.csv")):
        v = float(p["forward_speed_km_per_h"])
        b, q = float(p["average_seeding_depth_mm"]), float(p["qualified_rate_of_seeding_depth_percent"])
        m, cv = float(p["soil_covering_mass_g"]), float(p["coefficient_of_variation_percent"])
        o = find(field, V=v)
        rows_field.append([v, get(o, "B"), b, get(o, "Q"), q, get(o, "M"), m, get(o, "CV"), cv])
        if o:
            print(f"| {v:g} | {b:g} | {o['B']:.1f} | {rel(o['B'], b)} | {q:g} | {o['Q']:.0f} | {m:g} | {o['M']:.1f} | {rel(o['M'], m)} | {cv:g} | {o['CV']:.1f} | {rel(o['CV'], cv)} |")
        else:
            print(f"| {v:g} | {b:g} | - | - | {q:g} | - | {m:g} | - | - | {cv:g} | - | - |")

    if os.path.isdir(out):
        write_csv(os.path.join(out, "compare-ccd.csv"),
                  ["run", "H [mm]", "V [km/h]", "B_ours [mm]", "B_paper [mm]", "Q_ours [%]"], rows_ccd)
        write_csv(os.path.join(out, "compare-bbd.csv"),
                  ["run", "L [mm]", "N [r/min]", "V [km/h]", "M_ours [g]", "M_paper [g]", "CV_ours [%]", "CV_paper [%]"], rows_bbd)
        write_csv(os.path.join(out, "compare-field.csv"),
                  ["V [km/h]", "B_ours [mm]", "B_field [mm]", "Q_ours [%]", "Q_field [%]", "M_ours [g]", "M_field [g]",
                   "CV_ours [%]", "CV_field [%]"], rows_field)

    print("\n## Trends the paper states")
    trend("B rises with H", [(find(ccd, H=27.5, V=v), find(ccd, H=32.5, V=v), f"at V {v} km/h, H 27.5 -> 32.5 mm") for v in (2.38, 6.62)]
          + [(find(ccd, H=26.5, V=4.5), find(ccd, H=33.5, V=4.5), "at V 4.5 km/h, H 26.5 -> 33.5 mm")], "B")
    trend("B rises with V", [(find(ccd, H=h, V=2.38), find(ccd, H=h, V=6.62), f"at H {h} mm, V 2.38 -> 6.62 km/h") for h in (27.5, 32.5)]
          + [(find(ccd, H=30, V=1.5), find(ccd, H=30, V=7.5), "at H 30 mm, V 1.5 -> 7.5 km/h")], "B")
    # The BBD's runs at each V: its V = 1.5 and 7.5 km/h runs each pair L or N at +-1 with the
    # other at its centre (four runs per level), so the mean over all runs at a level balances L and N.
    for name, rows in (("BBD (mean over its runs at each V)", bbd), ("field series", field)):
        by_v = {}
        for r in rows:
            by_v.setdefault(round(r["V"], 2), []).append(r)
        vs = sorted(by_v)
        if len(vs) >= 3:
            mean = lambda k, v: sum(r[k] for r in by_v[v]) / len(by_v[v])
            ms = [mean("M", v) for v in vs]
            cvs = [mean("CV", v) for v in vs]
            peak = vs[ms.index(max(ms))]
            print(f"- {name}: M over V {vs} km/h = {[round(m, 1) for m in ms]} g: peak at {peak} km/h "
                  f"({'agrees' if 1.5 < peak < 7.5 else 'DISAGREES'}: the paper peaks near 4.5 km/h)")
            rising = all(b > a for a, b in zip(cvs, cvs[1:]))
            print(f"- {name}: CV over V = {[round(c, 1) for c in cvs]} %: {'rises' if rising else 'not monotonic'}; "
                  f"{cvs[0]:.1f} -> {cvs[-1]:.1f} % {'agrees' if cvs[-1] > cvs[0] else 'DISAGREES'} (the paper: rises with V)")


if __name__ == "__main__":
    main()
