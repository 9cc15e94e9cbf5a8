#!/usr/bin/env python3
"""Runs a packed seedsim system in libcosim (the Open Simulation Platform's co-simulation
engine, through libcosimpy), as an independent FMI master.

  libcosim_run.py SYSTEM_TOML --out CSV [--step H] [--stop T]

SYSTEM_TOML is the system.toml that `seedsim pack` writes (components with `fmu = "…"`).
Connections are made from [[connection]] entries and from [[coupling]] entries, expanded as
DESIGN.md's DEM–MBD body contract states (pose and velocity from `motion_from` to
`loads_from`, force and torque back). Parameters are set as initial values. libcosim's fixed-
step algorithm steps every slave from the same time and then transfers values: a Jacobi
scheme. The CSV has one row per communication point after t0, with the source of every connection
and [output].signals, full precision.
"""
import argparse
import csv
import os
import sys
import tomllib

MOTION = [f"pos.{a}" for a in "xyz"] + [f"quat.{a}" for a in "wxyz"] + [f"vel.{a}" for a in "xyz"] + [f"omega.{a}" for a in "xyz"]
LOADS = [f"force.{a}" for a in "xyz"] + [f"torque.{a}" for a in "xyz"]


def connections(system):
    conns = [(c["from"], c["to"]) for c in system.get("connection", [])]
    for c in system.get("coupling", []):
        b, m, d = c["body"], c["motion_from"], c["loads_from"]
        conns += [(f"{m}.{b}.{s}", f"{d}.{b}.{s}") for s in MOTION]
        conns += [(f"{d}.{b}.{s}", f"{m}.{b}.{s}") for s in LOADS]
    return conns


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("system")
    ap.add_argument("--out", required=True)
    ap.add_argument("--step", type=float)
    ap.add_argument("--stop", type=float)
    a = ap.parse_args()
    with open(a.system, "rb") as f:
        system = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(a.system))
    exp = system["experiment"]
    h = a.step if a.step is not None else exp["step"]
    stop = a.stop if a.stop is not None else exp["stop"]
    h_ns = round(h * 1e9)
    n_steps = round((stop - exp.get("start", 0.0)) / h)

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=h_ns)
    index, vrs = {}, {}
    for comp in system["component"]:
        path = os.path.join(base, comp["fmu"])
        idx = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=comp["name"]))
        if idx < 0:
            raise SystemExit(f"libcosim could not load {path}")
        index[comp["name"]] = idx
        vrs[comp["name"]] = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}

    def ref(signal):
        comp, _, var = signal.partition(".")
        if comp not in vrs or var not in vrs[comp]:
            raise SystemExit(f"{a.system}: unknown signal '{signal}'")
        return index[comp], vrs[comp][var]

    for comp in system["component"]:
        for name, value in comp.get("parameters", {}).items():
            s, v = ref(f"{comp['name']}.{name}")
            if not ex.real_initial_value(s, v, float(value)):
                raise SystemExit(f"libcosim refused parameter {comp['name']}.{name}")
    conns = connections(system)
    for src, dst in conns:
        s1, v1 = ref(src)
        s2, v2 = ref(dst)
        # connect_real_variables returns libcosim's status code (0 = success), not a bool.
        if ex.connect_real_variables(s1, v1, s2, v2) != 0:
            raise SystemExit(f"libcosim refused connection {src} -> {dst}")
    recorded = []
    for src, _ in conns:
        if src not in recorded:
            recorded.append(src)
    for sig in system.get("output", {}).get("signals", []):
        if sig not in recorded:
            recorded.append(sig)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    for k in range(1, n_steps + 1):
        if not ex.step(1):
            raise SystemExit(f"libcosim step {k} failed")
        row = [repr(k * h_ns * 1e-9)]
        for sig in recorded:
            s, v = ref(sig)
            row.append(repr(float(obs.last_real_values(s, [v])[0])))
        rows.append(row)
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + recorded)
        w.writerows(rows)
    print(f"libcosim: {n_steps} steps of {h} s, wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
