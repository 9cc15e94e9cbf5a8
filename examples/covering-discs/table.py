#!/usr/bin/env python3
"""Seed 000's measures for our covering-discs model, from a sweep made by sweep.sh (or one run).

Reads each complete run of OUT/runs/ (its spec.json: mbd.open_l.scale = opening angle [rad],
mbd.travel.scale = forward speed [m/s]; its signals.csv). Per run and seed (the paper's axes: "vertical"
= along the travel, x; "horizontal" = lateral, y):
- after covering: |dx|, |dy| of the seed when the roller's front reaches it (the discs have
  passed it by then; DEFAULT / PAPER_SCALE hold the unit's start geometry), from its position at
  SETTLED_AT = 0.2 s (at rest after its drop; the discs still 0.5 m away);
- after compaction: the change of |dx|, |dy| and of the seed height from then to the end of
  the run, for seeds the roller has passed by the end;
- sowing depth: the soil over the seed at the end (`tracked.NAME.depth`, highest particle top
  within 15 mm of it), against the paper's 30-50 mm;
- the largest soil particle speed while the unit moves over the ridges, against the paper's 1.49 / 1.84
  / 1.96 m/s at 0.75 / 1.11 / 1.47 m/s (open angle not stated; compared at every angle);
- heaped soil: the largest soil mass above the ridge tops during the run (`zone.heap.mass`), and
  the largest soil mass moved onto the seed row (`zone.row.mass` above its start value).
Prints a Markdown table and the trend directions seed 000 states, and writes the table as
OUT_DIR/compare.csv (one row per opening angle and speed; units in the headers; `_paper`
columns where seed 000 prints a number: the largest soil particle speed and the 30-50 mm sowing
depth range; its displacements are in figures only) for sweep.sh's plots. Usage:
python3 table.py OUT_DIR   (a sweep folder)   or   python3 table.py RUN_DIR   (one run)
"""
import csv
import glob
import json
import math
import os
import sys

# Start geometry of the unit (mbd/model.toml) [m]: disc rim centres and roller axle, x; and
# the seeds' positions (dem/scenario.toml, the factories' centres) [m]. A run that records
# seed7 is the paper-scale one (paper-scale/: the unit moved by +0.90 m, Table 4's seeds).
# ridge_end: the end of the ridges [m]; the largest particle speed is taken while the disc rim
# centres are at least a disc radius (0.15 m) before it (the discs later reach the bin's end
# wall, where the soil is squeezed against it).
DEFAULT = {"disc_x0": -0.20, "roller_x0": -0.48, "ridge_end": 0.90, "seeds": {"seed1": 0.35, "seed2": 0.65}}
PAPER_SCALE = {
    "disc_x0": 0.70,
    "roller_x0": 0.42,
    "ridge_end": 3.45,
    "seeds": {f"seed{k + 1}": 1.2 + 0.3 * k for k in range(7)},
}
# Time [s] of the seed's reference position: the seeds drop 0.2 s (default; paper scale 0.3 s)
# before the run starts and come to rest in its first 0.1 s; at 0.2 s the discs have moved 0.03 m
# and are still 0.5 m from the first seed.
SETTLED_AT = 0.2
# The roller touches soil this far ahead of its axle (radius 0.10 m + 20 mm) [m].
ROLLER_REACH = 0.12
# Seed 000 Section 3.1: maximum soil particle speed [m/s] against forward speed [m/s].
PAPER_MAX_SPEED = {0.75: 1.49, 1.11: 1.84, 1.47: 1.96}
SOWING_RANGE = (30.0, 50.0)  # mm, seed 000 Fig. 8 / Conclusion 2


def load(signals):
    rows = list(csv.DictReader(open(signals)))
    cols = {k: [float(r[k]) if r[k] != "" else math.nan for r in rows] for k in rows[0]}
    return cols


def measures(signals):
    s = load(signals)
    t, q = s["time"], s["mbd.travel.q"]
    g = PAPER_SCALE if "dem.tracked.seed7.dx" in s else DEFAULT
    DISC_X0, ROLLER_X0 = g["disc_x0"], g["roller_x0"]
    out = {"seeds": {}}
    for name, x0 in g["seeds"].items():
        key = f"dem.tracked.{name}"
        if f"{key}.dx" not in s:
            continue
        # After covering: first sample with the roller's front at the seed (else the last).
        k_cov = next((k for k in range(len(t)) if ROLLER_X0 + q[k] + ROLLER_REACH >= x0), None)
        passed_discs = k_cov is not None and DISC_X0 + q[k_cov] >= x0 + 0.15
        if k_cov is None:
            k_cov = len(t) - 1
            passed_discs = DISC_X0 + q[k_cov] >= x0 + 0.15
        if not passed_discs:
            continue
        # Displacements from the seed's position at SETTLED_AT (at rest after its drop, the discs
        # still far), not from the run start: the seed is still settling in the run's first 0.1 s.
        k_ref = next(k for k in range(len(t)) if t[k] >= SETTLED_AT - 1e-9)
        dx = [v - s[f"{key}.dx"][k_ref] for v in s[f"{key}.dx"]]
        dy = [v - s[f"{key}.dy"][k_ref] for v in s[f"{key}.dy"]]
        dz = s[f"{key}.dz"]
        seed = {"v_cov": abs(dx[k_cov]) * 1e3, "h_cov": abs(dy[k_cov]) * 1e3}
        end = len(t) - 1
        if ROLLER_X0 + q[end] >= x0 + ROLLER_REACH:
            seed["v_comp"] = abs(abs(dx[end]) - abs(dx[k_cov])) * 1e3
            seed["h_comp"] = abs(abs(dy[end]) - abs(dy[k_cov])) * 1e3
            seed["z_comp"] = (dz[end] - dz[k_cov]) * 1e3
            seed["depth"] = s[f"{key}.depth"][end] * 1e3
        out["seeds"][name] = seed
    moving = [k for k in range(len(t)) if q[k] > 0.0 and DISC_X0 + q[k] <= g["ridge_end"] - 0.15]
    out["max_speed"] = max(s["dem.dem.max_speed"][k] for k in moving) if moving else math.nan
    out["heap"] = max(s["dem.zone.heap.mass"])
    out["row"] = max(s["dem.zone.row.mass"]) - s["dem.zone.row.mass"][0]
    return out


def mean(vals):
    vals = [v for v in vals if not math.isnan(v)]
    return sum(vals) / len(vals) if vals else math.nan


def fmt(v, p=1):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{p}f}"


def collect(out):
    runs = {}
    specs = sorted(glob.glob(os.path.join(out, "runs", "*", "spec.json")))
    if specs:
        # Every complete run of the sweep (its spec.json names the factor values), so a sweep
        # still running or stopped part-way gives its table so far.
        for spec in specs:
            d = os.path.dirname(spec)
            par = json.load(open(spec))["parameters"]
            a = round(math.degrees(par["mbd.open_l.scale"]))
            v = round(par["mbd.travel.scale"], 2)
            if os.path.exists(os.path.join(d, "complete.json")):
                found = glob.glob(os.path.join(d, "**", "signals.csv"), recursive=True)
                if found:
                    runs[(a, v)] = measures(found[0])
            elif os.path.exists(os.path.join(d, "signals.partial.csv")):
                # A run stopped by the blow-up guard (dem max_speed) after every measure was read
                # (the discs leave the bin through its end wall at the higher speeds): its rows up
                # to the stop are those of a complete run, so it is used, and flagged.
                m = measures(os.path.join(d, "signals.partial.csv"))
                if len(m["seeds"]) == 2 and all("depth" in x for x in m["seeds"].values()):
                    m["partial"] = True
                    runs[(a, v)] = m
    elif os.path.exists(os.path.join(out, "signals.csv")):
        runs[("?", "?")] = measures(os.path.join(out, "signals.csv"))
    return runs


# The columns of compare.csv, in order: (header, key of the row dict).
CSV_COLUMNS = [
    ("opening angle [deg]", "angle"),
    ("speed [m/s]", "speed"),
    ("seeds", "seeds"),
    ("vertical_after_covering_ours [mm]", "v_cov"),
    ("horizontal_after_covering_ours [mm]", "h_cov"),
    ("vertical_change_by_compaction_ours [mm]", "v_comp"),
    ("horizontal_change_by_compaction_ours [mm]", "h_comp"),
    ("height_change_by_compaction_ours [mm]", "z_comp"),
    ("sowing_depth_ours [mm]", "depth"),
    ("sowing_depth_paper_min [mm]", "depth_min"),
    ("sowing_depth_paper_max [mm]", "depth_max"),
    ("max_soil_speed_ours [m/s]", "max_speed"),
    ("max_soil_speed_paper [m/s]", "max_speed_paper"),
    ("heaped_soil_ours [kg]", "heap"),
    ("soil_onto_row_ours [kg]", "row"),
]


def cell(v):
    """A CSV cell: empty for a missing value."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([h for h, _ in columns])
        for r in rows:
            w.writerow([cell(r.get(k)) for _, k in columns])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/covering-discs-sweep"
    runs = collect(out)
    print("| opening angle [deg] | speed [m/s] | seeds | vertical after covering [mm] | horizontal after covering [mm] | vertical change by compaction [mm] | horizontal change by compaction [mm] | height change by compaction [mm] | sowing depth [mm] (paper 30-50) | max soil speed ours [m/s] | paper [m/s] | diff | heaped soil [kg] | soil onto the row [kg] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    agg = {}
    csv_rows = []
    for key in sorted(runs, key=str):
        m = runs[key]
        sd = m["seeds"].values()
        row = {f: mean([x.get(f, math.nan) for x in sd]) for f in ("v_cov", "h_cov", "v_comp", "h_comp", "z_comp", "depth")}
        agg[key] = row
        p = PAPER_MAX_SPEED.get(key[1])
        diff = f"{(m['max_speed'] - p) / p:+.0%}" if p else "-"
        seeds = f"{len(m['seeds'])}" + (" (run stopped after its measures)" if m.get("partial") else "")
        # A single run's folder has no factor values ("?"): empty cells.
        csv_rows.append(dict(row, angle=None if key[0] == "?" else key[0], speed=None if key[1] == "?" else key[1], seeds=len(m["seeds"]), depth_min=SOWING_RANGE[0],
                             depth_max=SOWING_RANGE[1], max_speed=m["max_speed"], max_speed_paper=p, heap=m["heap"], row=m["row"]))
        print(f"| {key[0]} | {key[1]} | {seeds} | {fmt(row['v_cov'])} | {fmt(row['h_cov'])} | {fmt(row['v_comp'])} | {fmt(row['h_comp'])} | {fmt(row['z_comp'])} | {fmt(row['depth'])} | {fmt(m['max_speed'], 2)} | {fmt(p, 2)} | {diff} | {fmt(m['heap'], 3)} | {fmt(m['row'], 3)} |")
    if os.path.isdir(out):
        write_csv(os.path.join(out, "compare.csv"), CSV_COLUMNS, csv_rows)
    print()
    print("Trends seed 000 states (lowest against highest level of the other factor held):")
    angles = sorted({k[0] for k in agg if k[0] != "?"})
    speeds = sorted({k[1] for k in agg if k[1] != "?"})

    def check(label, lo, hi, field, rises):
        if lo in agg and hi in agg:
            a, b = agg[lo][field], agg[hi][field]
            if math.isnan(a) or math.isnan(b):
                return
            ok = b > a if rises else b < a
            print(f"- {label}: {a:.1f} -> {b:.1f} mm: {'agrees' if ok else 'DISAGREES'}")

    if len(speeds) >= 2:
        for a in angles:
            lo, hi = (a, speeds[0]), (a, speeds[-1])
            check(f"{a} deg, vertical after covering rises with speed {speeds[0]} -> {speeds[-1]} m/s", lo, hi, "v_cov", True)
            check(f"{a} deg, horizontal after covering falls with speed {speeds[0]} -> {speeds[-1]} m/s", lo, hi, "h_cov", False)
    if len(angles) >= 2:
        for v in speeds:
            lo, hi = (angles[0], v), (angles[-1], v)
            check(f"{v} m/s, vertical after covering falls with angle {angles[0]} -> {angles[-1]} deg", lo, hi, "v_cov", False)
            check(f"{v} m/s, horizontal after covering falls with angle {angles[0]} -> {angles[-1]} deg", lo, hi, "h_cov", False)
    if len(angles) >= 2:
        for v in speeds:
            lo, hi = (angles[0], v), (angles[-1], v)
            if lo in runs and hi in runs:
                a, b = runs[lo]["heap"], runs[hi]["heap"]
                print(f"- {v} m/s, heaped soil falls with angle {angles[0]} -> {angles[-1]} deg (Fig. 6): {a:.3f} -> {b:.3f} kg: {'agrees' if b < a else 'DISAGREES'}")
    for v in speeds:
        ms = [runs[(a, v)]["max_speed"] for a in angles if (a, v) in runs]
        if ms:
            print(f"- max soil particle speed at {v} m/s over the angles: {min(ms):.2f}-{max(ms):.2f} m/s (paper {PAPER_MAX_SPEED.get(v, math.nan)} m/s)")
    if len(speeds) >= 2:
        for a in angles:
            ms = [runs[(a, v)]["max_speed"] for v in speeds if (a, v) in runs]
            mono = all(x < y for x, y in zip(ms, ms[1:]))
            print(f"- {a} deg: max soil particle speed rises with forward speed: {' -> '.join(f'{x:.2f}' for x in ms)} m/s: {'agrees' if mono else 'DISAGREES'}")
    if len(speeds) >= 2:
        for a in angles:
            lo, hi = (a, speeds[0]), (a, speeds[-1])
            if lo in agg and hi in agg:
                print(
                    f"- {a} deg, change by compaction at {speeds[0]} -> {speeds[-1]} m/s (paper: no obvious change with speed): "
                    f"vertical {agg[lo]['v_comp']:.1f} -> {agg[hi]['v_comp']:.1f} mm, horizontal {agg[lo]['h_comp']:.1f} -> {agg[hi]['h_comp']:.1f} mm, "
                    f"sowing depth {agg[lo]['depth']:.1f} -> {agg[hi]['depth']:.1f} mm"
                )
    comp = [agg[k][f] for k in agg for f in ("v_comp", "h_comp") if not math.isnan(agg[k][f])]
    if comp:
        print(f"- compaction changes the seed position little (paper: no obvious change with speed): changes {min(comp):.1f}-{max(comp):.1f} mm")
    depth = [agg[k]["depth"] for k in agg if not math.isnan(agg[k]["depth"])]
    if depth:
        inside = sum(SOWING_RANGE[0] <= d <= SOWING_RANGE[1] for d in depth)
        print(f"- sowing depth after compaction {min(depth):.1f}-{max(depth):.1f} mm, {inside} of {len(depth)} runs inside the paper's 30-50 mm")


if __name__ == "__main__":
    main()
