#!/usr/bin/python3
"""Regression check: a short deterministic run against its stored history.

    check_regression.py --fsi BIN --prm CASE.prm --out DIR --reference REF.csv \
                        [--set "A/B=v"]... [--tolerance REL]

Runs the case (fields off) in a fresh DIR and compares DIR/history.csv with
REF.csv. By default the two must be byte-identical: the solvers are
deterministic for any thread count, so on the machine and compiler that made
the reference any difference is a change of behaviour. With --tolerance (or
the environment variable FSI_REGRESSION_TOLERANCE, for another platform) the
files must instead agree column by column to that relative tolerance, with an
absolute floor of 1e-300 (numdiff -r REL -a 1e-300 semantics, implemented here
so that the column of the first difference can be named).

To refresh a reference after a change of behaviour that is intended (say why
in the commit): FSI_UPDATE_REFERENCES=1 ctest -L regression, then commit the
changed tests/regression/*.csv files.
"""
import argparse
import csv
import os
import shlex
import shutil
import subprocess
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def compare(out, ref, rtol, atol=None):
    """Returns a list of lines describing the differences (empty: agree)."""
    with open(out, "rb") as a, open(ref, "rb") as b:
        if a.read() == b.read():
            return []
    head_o, rows_o = read(out)
    head_r, rows_r = read(ref)
    msgs = []
    if head_o != head_r:
        return [f"header differs:\n  run:       {','.join(head_o)}\n  reference: {','.join(head_r)}"]
    if len(rows_o) != len(rows_r):
        msgs.append(f"row count differs: run {len(rows_o)}, reference {len(rows_r)}")
    # A difference is measured against the column's scale (its largest
    # magnitude in the reference), so that a column that crosses zero is not
    # judged by its values near zero.
    scale = {}
    for rr in rows_r:
        for name, sr in zip(head_r, rr):
            try:
                scale[name] = max(scale.get(name, 0.), abs(float(sr)))
            except ValueError:
                pass
    worst = {}
    for i, (ro, rr) in enumerate(zip(rows_o, rows_r)):
        for name, so, sr in zip(head_o, ro, rr):
            if so == sr:
                continue
            try:
                vo, vr = float(so), float(sr)
            except ValueError:
                worst.setdefault(name, (float("inf"), i, so, sr))
                continue
            if atol is not None and abs(vo - vr) <= atol:
                continue
            d = abs(vo - vr) / max(scale.get(name, 0.), 1e-300)
            if d > worst.get(name, (-1.0,))[0]:
                worst[name] = (d, i, so, sr)
    for name, (d, i, so, sr) in sorted(worst.items(), key=lambda kv: -kv[1][0]):
        if rtol is None or d > rtol:
            msgs.append(f"{name}: largest difference {d:.3e} of the column's scale at row {i + 1} "
                        f"(run {so}, reference {sr})")
    if rtol is None and not msgs:
        msgs.append("files differ in bytes only (formatting)")
    return msgs


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--reference", required=True)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--tolerance", type=float,
                   default=(float(os.environ["FSI_REGRESSION_TOLERANCE"])
                            if os.environ.get("FSI_REGRESSION_TOLERANCE") else None))
    p.add_argument("--abs-tolerance", type=float,
                   default=float(os.environ.get("FSI_REGRESSION_ABS_TOLERANCE", "1e-9")))
    a = p.parse_args()

    shutil.rmtree(a.out, ignore_errors=True)
    cmd = [a.fsi, a.prm, "--output", a.out, "--set", "Output/Write fields=false",
           "--set", "Output/Progress interval=10"]
    for s in a.set:
        cmd += ["--set", s.replace("<sc>", ";")]
    print("run:", " ".join(shlex.quote(c) for c in cmd), flush=True)
    if subprocess.run(cmd).returncode != 0:
        print("fsi failed")
        sys.exit(1)
    history = os.path.join(a.out, "history.csv")
    if os.environ.get("FSI_UPDATE_REFERENCES"):
        shutil.copyfile(history, a.reference)
        print(f"reference written: {a.reference}")
        sys.exit(0)
    if not os.path.exists(a.reference):
        print(f"no reference {a.reference}: make it with FSI_UPDATE_REFERENCES=1")
        sys.exit(1)
    msgs = compare(history, a.reference, a.tolerance,
                   a.abs_tolerance if a.tolerance is not None else None)
    n_rows = len(read(history)[1])
    if msgs:
        print(f"history differs from {a.reference}:")
        for m in msgs:
            print("  " + m)
        sys.exit(1)
    how = "byte-identical" if a.tolerance is None else f"within relative {a.tolerance:g}"
    print(f"history ({n_rows} rows) {how} to the reference")


if __name__ == "__main__":
    main()
