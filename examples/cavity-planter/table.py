#!/usr/bin/env python3
"""Seed 003's results for our cavity planter beside the paper's, from the sweeps of sweep.sh.

Reads OUT/<soil>/<part>/results.csv (soil = sandy, loam; factor dem.soil.moisture [%]) and
OUT/ratio/<part>/results.csv (factor mbd.axle_l.speed [rad/s], Table 4) and each run's
signals.csv. Per run (after the start-up, t >= T0): the machine's mean forward speed and the
traction-wheel slip s = 1 - v / (omega_w R_w); the frame's sinkage ("soil drop"); per cavity
former and insertion (the tip, 0.16 m below the former's reference point, under the settled
surface): the largest |F| of the soil force on the former (x-z, step-averaged), the entry
resistance of seed 003 Section 3.5 (their "average value of the maximum resistance": our mean of
the per-insertion maxima), the depth reached and the tip's horizontal ground travel while in the
soil (0 for a perfectly vertical insertion). Prints Markdown tables with the paper's values
(/work/shared/data/seeds/003_*.csv or SEED_DATA) and the relative differences, then the trend
directions the paper states. Writes the tables as OUT_DIR/compare-entry.csv (per soil and water
content: entry resistance left and right, ours beside the paper's) and OUT_DIR/compare-speed.csv
(mean speed ours beside the paper's, slip, sinkage), units in the headers and an empty cell where
a value is missing, for sweep.sh's plots. Usage: python3 table.py OUT_DIR
"""
import csv
import glob
import math
import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from compare_csv import write_csv  # noqa: E402  (examples/compare_csv.py, shared by the machines)

R_W = 0.16        # m, traction wheel radius (mbd/model.toml)
TIP = 0.16        # m, tip below the former's reference point (dem/scenario.toml)
T0 = 0.3          # s, start of the averaging window (drivers ramp over 0.1 s)
SOILS = {"sandy": "sandy soil", "loam": "sandy loam"}


def paper():
    base = os.environ.get("SEED_DATA", "/work/shared/data/seeds")
    entry, speed = {}, {}
    p = os.path.join(base, "003_entry_resistance_sim.csv")
    if os.path.exists(p):
        for r in csv.DictReader(open(p)):
            soil = "loam" if "loam" in r["soil_type"] else "sandy"
            entry[(soil, r["cavity_seeder_side"], float(r["water_content_percent"]))] = float(
                r["average_of_max_entry_resistance_N"]
            )
    p = os.path.join(base, "003_forward_speed_and_slip_sim.csv")
    if os.path.exists(p):
        for r in csv.DictReader(open(p)):
            if r["quantity"] == "average speed of cavity planter":
                soil = "loam" if "loam" in r["soil_type"] else "sandy"
                speed[(soil, float(r["water_content_percent"]))] = float(r["value"])
    return entry, speed


def measures(path):
    rows = list(csv.DictReader(open(path)))
    col = lambda name: [float(r[name]) for r in rows]
    t = col("time")
    surf = float(rows[0]["dem.bed.surface_z"])
    out = {}
    k0 = next(i for i, v in enumerate(t) if v >= T0)
    dt = t[-1] - t[k0]
    travel, wheel, lift = col("mbd.travel.q"), col("mbd.axle_l.q"), col("mbd.lift.q")
    v = (travel[-1] - travel[k0]) / dt
    w = (wheel[-1] - wheel[k0]) / dt
    out["speed"] = v
    out["slip"] = 1.0 - v / (w * R_W)
    out["sinkage"] = -min(lift)
    for side in ("l", "r"):
        x, z = col(f"mbd.former_{side}.pos.x"), col(f"mbd.former_{side}.pos.z")
        fx, fz = col(f"dem.former_{side}.force.x"), col(f"dem.former_{side}.force.z")
        eps, cur = [], None
        for i in range(len(t)):
            inside = z[i] - TIP < surf
            if inside and cur is None:
                cur = [i, i]
            elif inside:
                cur[1] = i
            elif cur is not None:
                eps.append(cur)
                cur = None
        # Only complete insertions (in and out again) after the start-up ramp.
        eps = [e for e in eps if t[e[0]] >= 0.1]
        fmax = [max(math.hypot(fx[i], fz[i]) for i in range(a, b + 1)) for a, b in eps]
        depth = [surf - min(z[i] - TIP for i in range(a, b + 1)) for a, b in eps]
        excursion = [max(x[a : b + 1]) - min(x[a : b + 1]) for a, b in eps]
        drift = [x[b] - x[a] for a, b in eps]
        machine = [travel[b] - travel[a] for a, b in eps]
        out[side] = dict(n=len(eps), f=fmax, depth=depth, exc=excursion, drift=drift, machine=machine)
    return out


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def load(out, soil, factor):
    res = {}
    for part in sorted(glob.glob(os.path.join(out, soil, "*", "results.csv"))):
        d = os.path.dirname(part)
        for r in csv.DictReader(open(part)):
            found = glob.glob(os.path.join(d, "runs", f"{int(r['run']):03d}", "**", "signals.csv"), recursive=True)
            if found:
                res[round(float(r[factor]), 3)] = measures(found[0])
    return res


def rel(a, b):
    return f"{(a - b) / abs(b):+.0%}" if b else "-"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/cavity-planter-sweep"
    entry, speed = paper()
    ours = {s: load(out, s, "dem.soil.moisture") for s in SOILS}
    print("| soil | water [%] | side | insertions | entry resistance ours [N] | paper [N] | diff | depth [mm] | tip x drift / machine travel in soil [mm] |")
    print("|---|---|---|---|---|---|---|---|---|")
    entry_rows, speed_rows = [], []
    for s in SOILS:
        for m in sorted(ours[s]):
            o = ours[s][m]
            entry_rows.append([SOILS[s], m, mean(o["l"]["f"]), entry.get((s, "left", m)), mean(o["r"]["f"]), entry.get((s, "right", m)),
                               o["l"]["n"], o["r"]["n"], 1e3 * mean(o["l"]["depth"] + o["r"]["depth"])])
            for side, name in (("l", "left"), ("r", "right")):
                o = ours[s][m][side]
                f = mean(o["f"])
                p = entry.get((s, name, m))
                print(f"| {SOILS[s]} | {m:g} | {name} | {o['n']} | {f:.1f} | {p if p else '-'} | {rel(f, p) if p else '-'} | {1e3 * mean(o['depth']):.1f} | {1e3 * mean(o['drift']):+.1f} / {1e3 * mean(o['machine']):.1f} |")
    print()
    print("| soil | water [%] | mean speed ours [mm/s] | paper [mm/s] | diff | slip ours | sinkage [mm] |")
    print("|---|---|---|---|---|---|---|")
    for s in SOILS:
        for m in sorted(ours[s]):
            o = ours[s][m]
            p = speed.get((s, m))
            speed_rows.append([SOILS[s], m, 1e3 * o["speed"], abs(p) if p else None, o["slip"], 1e3 * o["sinkage"]])
            # The paper's speeds are negative (its x axis points backward).
            print(f"| {SOILS[s]} | {m:g} | {1e3 * o['speed']:.1f} | {p if p else '-'} | {rel(1e3 * o['speed'], abs(p)) if p else '-'} | {o['slip']:.3f} | {1e3 * o['sinkage']:.1f} |")
    if os.path.isdir(out):
        write_csv(os.path.join(out, "compare-entry.csv"),
                  ["soil", "water content [%]", "entry_resistance_left_ours [N]", "entry_resistance_left_paper [N]",
                   "entry_resistance_right_ours [N]", "entry_resistance_right_paper [N]", "insertions_left", "insertions_right",
                   "depth_ours [mm]"], entry_rows)
        write_csv(os.path.join(out, "compare-speed.csv"),
                  ["soil", "water content [%]", "speed_ours [mm/s]", "speed_paper [mm/s]", "slip_ours [-]", "sinkage_ours [mm]"],
                  speed_rows)
    print()
    print("Trends the paper states:")
    def say(label, ok, detail):
        print(f"- {label}: {detail}: {'agrees' if ok else 'DISAGREES'}")
    levels = sorted(set(ours["sandy"]) & set(ours["loam"]))
    for m in levels:
        a, b = ours["sandy"][m], ours["loam"][m]
        say(f"{m:g} %: slip on sandy loam higher than on sandy soil (Conclusion 1)", b["slip"] > a["slip"], f"{a['slip']:.3f} -> {b['slip']:.3f}")
        fa = mean(a["l"]["f"] + a["r"]["f"])
        fb = mean(b["l"]["f"] + b["r"]["f"])
        say(f"{m:g} %: entry resistance of sandy loam higher than sandy soil (Conclusion 2)", fb > fa, f"{fa:.1f} -> {fb:.1f} N")
    for s in SOILS:
        ms = sorted(ours[s])
        if len(ms) >= 2:
            f = [mean(ours[s][m]["l"]["f"] + ours[s][m]["r"]["f"]) for m in ms]
            say(f"{SOILS[s]}: entry resistance rises with water content {ms[0]:g} -> {ms[-1]:g} % (Conclusion 2, 'basically')", f[-1] > f[0],
                " / ".join(f"{v:.1f}" for v in f) + " N")
        if s == "loam" and len(ms) >= 3:
            k = f.index(max(f))
            say("sandy loam: entry resistance first rises, then falls with water content (Section 3.5)", 0 < k < len(f) - 1,
                f"largest at {ms[k]:g} % (paper: 6 %)")
        if s == "loam" and len(ms) >= 2:
            sl = [ours[s][m]["slip"] for m in ms]
            say(f"sandy loam: slip rises with water content (Section 3.3)", sl[-1] > sl[0], " / ".join(f"{v:.3f}" for v in sl))
    dr = [e for s in SOILS for m in ours[s] for side in "lr" for e in ours[s][m][side]["drift"]]
    mt = [e for s in SOILS for m in ours[s] for side in "lr" for e in ours[s][m][side]["machine"]]
    if dr:
        print(f"- tip horizontal ground drift while in the soil over all insertions: mean {1e3 * mean(dr):+.1f} mm, "
              f"range {1e3 * min(dr):+.1f} to {1e3 * max(dr):+.1f} mm, while the machine moved {1e3 * mean(mt):.1f} mm "
              f"(no slip: 0; a slipping machine moves less than the compensation assumes, so the tip drifts backward)")
    ratio = load(out, "ratio", "mbd.axle_l.speed")
    if ratio and 12.0 in ours["loam"]:
        ratio[3.2] = ours["loam"][12.0]   # Table 4 case 3 is the default wheel speed
    if ratio:
        print()
        print("| traction wheel [rad/s] | ratio 11.5 / wheel | slip | tip drift in soil, left / right [mm] (+ forward) |")
        print("|---|---|---|---|")
        for w in sorted(ratio, reverse=True):
            o = ratio[w]
            print(f"| {w:g} | {11.5 / w:.2f} | {o['slip']:.3f} | {1e3 * mean(o['l']['drift']):+.1f} / {1e3 * mean(o['r']['drift']):+.1f} |")
        ws = sorted(ratio)
        d = [mean(ratio[w]["l"]["drift"] + ratio[w]["r"]["drift"]) for w in ws]
        say("Table 4: the trajectory moves backward as the traction wheel speed decreases (Section 3.4)",
            all(d[i] < d[i + 1] for i in range(len(d) - 1)), " / ".join(f"{1e3 * v:+.1f}" for v in d) + " mm from the slowest wheel up")


if __name__ == "__main__":
    main()
