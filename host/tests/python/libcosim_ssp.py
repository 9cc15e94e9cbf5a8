#!/usr/bin/env python3
"""Opens an SSP System Structure Description (.ssd, or an .ssp archive) in libcosim (through
libcosimpy) with the step of its DefaultExperiment annotation, runs it, and writes the values
of the given signals after every step.

  libcosim_ssp.py SSD --steps N --step H --out CSV SIGNAL...

SIGNAL is component.variable. libcosim reads the components, their parameter sets, the
connections and the fixed-step algorithm's base step from the file itself; H is only used to
label the rows.
"""
import argparse
import csv
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ssd")
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--step", type=float, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("signals", nargs="+")
    a = ap.parse_args()

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_ssp_file(ssp_path=a.ssd)
    n = ex.num_slaves()
    if n <= 0:
        raise SystemExit(f"libcosim loaded no components from {a.ssd}")
    index, vrs = {}, {}
    for info in ex.slave_infos():
        name = info.name.decode()
        index[name] = info.index
        vrs[name] = {v.name.decode(): v.reference for v in ex.slave_variables(info.index)}
    refs = []
    for sig in a.signals:
        comp, _, var = sig.partition(".")
        if comp not in vrs or var not in vrs[comp]:
            raise SystemExit(f"libcosim has no {sig} (components: {sorted(vrs)})")
        refs.append((index[comp], vrs[comp][var]))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    for k in range(1, a.steps + 1):
        if not ex.step(1):
            raise SystemExit(f"libcosim step {k} failed")
        rows.append([repr(k * a.step)] + [repr(float(obs.last_real_values(s, [v])[0])) for s, v in refs])
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + a.signals)
        w.writerows(rows)
    print(f"libcosim: {n} components from {a.ssd}, {a.steps} steps, wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
