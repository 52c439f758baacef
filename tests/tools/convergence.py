#!/usr/bin/python3
"""Mesh-convergence study of one history value.

    convergence.py --fsi BIN --prm CASE.prm --out DIR --column tip_uy
                   --level "A/B=v<sc>C/D=w" --level ... [--rate-min R --rate-max R]
                   [--expected V --rtol T --check-level K]

Runs the case once per --level (coarse to fine, each halving h), reads the last
value of COLUMN, prints the differences between successive levels and the
observed order p = log2(d_k / d_{k+1}) of each triple, and the Richardson
extrapolation from the three finest. Fails if the order of the finest triple is
outside [rate-min, rate-max], or if level K differs from EXPECTED by more than RTOL.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

import numpy as np


def last_value(path, column):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return data[-1, header.index(column)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--column", required=True)
    p.add_argument("--level", action="append", required=True)
    p.add_argument("--rate-min", type=float)
    p.add_argument("--rate-max", type=float)
    p.add_argument("--expected", type=float)
    p.add_argument("--rtol", type=float)
    p.add_argument("--check-level", type=int, default=0)
    p.add_argument("--positive-decreasing", action="store_true",
                   help="fail unless the value is positive and decreases from level to level")
    p.add_argument("--coarse-vs-finest", type=float,
                   help="fail if level 0 differs from the finest level by more than this")
    a = p.parse_args()
    values = []
    for k, level in enumerate(a.level):
        out = os.path.join(a.out, f"level{k}")
        shutil.rmtree(out, ignore_errors=True)
        cmd = [a.fsi, a.prm, "--output", out, "--set", "Output/Progress interval=0",
               "--set", "Output/Write fields=false"]
        for s in level.split("<sc>"):
            cmd += ["--set", s]
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL)
        if r.returncode != 0:
            print(f"fsi failed on level {k}: {level}")
            sys.exit(1)
        values.append(last_value(os.path.join(out, "history.csv"), a.column))
        print(f"level {k} ({level}): {a.column} = {values[-1]:.10e}")
    ok = True
    d = [abs(values[k + 1] - values[k]) for k in range(len(values) - 1)]
    rates = [math.log2(d[k] / d[k + 1]) if d[k + 1] > 0 and d[k] > 0 else float("nan")
             for k in range(len(d) - 1)]
    for k, r in enumerate(rates):
        print(f"observed order from levels {k}-{k + 2}: {r:.3f}")
    if len(values) >= 3:
        pr = rates[-1]
        extrap = values[-1] + (values[-1] - values[-2]) / (2 ** pr - 1)
        print(f"Richardson extrapolation (order {pr:.3f}): {extrap:.10e}")
        for k, v in enumerate(values):
            print(f"  level {k}: relative error vs extrapolation {abs(v - extrap) / abs(extrap):.3e}")
    if a.positive_decreasing:
        dec = all(v > 0 for v in values) and all(b < a_ for a_, b in zip(values, values[1:]))
        print(f"positive and decreasing under refinement: {dec}")
        ok = ok and dec
    if a.coarse_vs_finest is not None:
        err = abs(values[0] - values[-1]) / abs(values[-1])
        print(f"coarsest vs finest level: {100 * err:.3f} % (allowed {100 * a.coarse_vs_finest:.2f} %)")
        ok = ok and err <= a.coarse_vs_finest
    if a.rate_min is not None and not (a.rate_min <= rates[-1] <= a.rate_max):
        print(f"order {rates[-1]:.3f} outside [{a.rate_min}, {a.rate_max}]")
        ok = False
    if a.expected is not None:
        v = values[a.check_level]
        err = abs(v - a.expected) / abs(a.expected)
        print(f"level {a.check_level}: {v:.10e} vs expected {a.expected:.10e}: "
              f"{100 * err:.3f} % (allowed {100 * a.rtol:.3f} %)")
        ok = ok and err <= a.rtol
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
