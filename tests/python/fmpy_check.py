#!/usr/bin/env python3
"""Interop checks of seedsim FMUs with fmpy (the reference FMI tool in Python).

  fmpy_check.py validate FMU...
      fmpy's validation of each FMU (modelDescription against the XSD and the rules of the
      standard); prints every problem and exits 1 if there is any.
  fmpy_check.py simulate FMU --step H --stop T --out CSV [--input NAME=VALUE]... [--param NAME=VALUE]...
      fmpy.simulate_fmu with constant input signals (a table row at every communication
      point); writes every output (or the
      --output names) with full precision (repr) to CSV, one row per communication point.
"""
import argparse
import csv
import sys


def validate(paths):
    from fmpy.validation import validate_fmu

    bad = 0
    for path in paths:
        problems = validate_fmu(path)
        for p in problems:
            print(f"{path}: {p}")
        bad += len(problems)
        if not problems:
            print(f"{path}: valid")
    return 1 if bad else 0


def pairs(items):
    out = {}
    for item in items or []:
        name, _, value = item.partition("=")
        if not _:
            raise SystemExit(f"expected NAME=VALUE, got '{item}'")
        out[name] = float(value)
    return out


def simulate(args):
    import numpy as np
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(args.fmu)
    inputs = pairs(args.input)
    signals = None
    if inputs:
        dtype = [("time", np.float64)] + [(n, np.float64) for n in inputs]
        vals = tuple(inputs.values())
        # One row per communication point, at the times fmpy itself computes (start + k*h):
        # fmpy then interpolates with weights exactly 0 and 1, so the FMU receives the values
        # as given (two rows only would give w0*v + (1 - w0)*v, off by an ulp at times).
        n = int(round(args.stop / args.step))
        signals = np.array([(k * args.step,) + vals for k in range(n + 1)], dtype=dtype)
    outputs = args.output or [v.name for v in md.modelVariables if v.causality == "output"]
    result = simulate_fmu(
        args.fmu,
        start_time=0.0,
        stop_time=args.stop,
        output_interval=args.step,
        input=signals,
        start_values=pairs(args.param),
        output=outputs,
    )
    with open(args.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + outputs)
        for row in result:
            w.writerow([repr(float(row["time"]))] + [repr(float(row[n])) for n in outputs])
    print(f"wrote {len(result)} rows to {args.out}")
    return 0


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("validate")
    v.add_argument("fmus", nargs="+")
    s = sub.add_parser("simulate")
    s.add_argument("fmu")
    s.add_argument("--step", type=float, required=True)
    s.add_argument("--stop", type=float, required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--input", action="append")
    s.add_argument("--param", action="append")
    s.add_argument("--output", action="append")
    a = ap.parse_args()
    return validate(a.fmus) if a.cmd == "validate" else simulate(a)


if __name__ == "__main__":
    sys.exit(main())
