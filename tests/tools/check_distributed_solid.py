#!/usr/bin/python3
"""The distributed solid (Structure/Linear solver = Amesos or CG-AMG) gives the
displacements of the whole solid on one rank, on any number of ranks (issue 18 B,
label mpi).

    check_distributed_solid.py --fsi BIN --mpirun MPIRUN --prm CASE.prm --workdir DIR
        --solver Amesos [--ranks 1 2] [--reference "band Cholesky"]
        [--columns tip_ux tip_uy ...] [--rtol 1e-9] [--set "A/B=v"]...

Runs CASE with `Structure/Linear solver/Type = SOLVER` on each number of ranks
of --ranks, and, with --reference, once on one rank with that solver (the
reference; else the first of --ranks is). For every other run it checks:
- the exit status is 0 and stderr has no line but the progress lines;
- log.txt says the solid was distributed over N ranks with SOLVER;
- every column of --columns in history.h5 (default: every column the solid
  writes) equals the reference's to RTOL times the column's largest magnitude
  (the Newton iterations stop at their tolerances; the ranks sum the forces
  of the dofs they share in another order);
- the solid's series: solid.pvd lists one .pvtu per output time, each lists
  N pieces that exist.
It also checks that the reference moved: the largest magnitude of each
compared displacement column is above 1e-6 m.

With --restart-at T1 (and the last of --ranks, N): a run on N ranks to T1,
then `--restart` on N + 1 ranks is refused with one line and exit 2 (the
checkpoint's vectors are numbered for N ranks), and `--restart` on N ranks to
the end time gives the uninterrupted N-rank run's columns to RTOL.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_mpi_run import PROGRESS  # noqa: E402

SOLID_COLUMNS = ["E_S_kin", "E_S_el", "E_S", "W_ext", "W_imposed", "von_mises_max"]


def run(a, n, solver, name, extra=()):
    out = os.path.join(a.workdir, name)
    cmd = shlex.split(a.mpirun) + ["-q", "--oversubscribe", "-np", str(n), a.fsi, a.prm,
                                   "--output", out,
                                   "--set", "Structure/Linear solver/Type=" + solver]
    for s in a.set:
        cmd += ["--set", s]
    cmd += list(extra)
    r = subprocess.run(cmd, capture_output=True, text=True)
    lines = [line for line in r.stderr.replace("\r", "\n").splitlines()
             if line.strip() and not PROGRESS.match(line)]
    return out, r.returncode, lines


def history(directory):
    with h5py.File(os.path.join(directory, "history.h5"), "r") as f:
        return {k: np.array(f[k]) for k in f.keys() if isinstance(f[k], h5py.Dataset)}


def check_pieces(directory, n):
    errors = []
    root = ET.parse(os.path.join(directory, "solid.pvd")).getroot()
    files = [d.get("file") for d in root.iter("DataSet")]
    if not files:
        errors.append(f"{directory}: solid.pvd lists no output")
    for name in files:
        if not name.endswith(".pvtu"):
            errors.append(f"{directory}: solid.pvd lists {name}, not a .pvtu")
            continue
        pieces = [p.get("Source") for p in ET.parse(os.path.join(directory, name)).getroot()
                  .iter("Piece")]
        if len(pieces) != n:
            errors.append(f"{directory}/{name}: {len(pieces)} pieces for {n} ranks")
        for p in pieces:
            if not os.path.isfile(os.path.join(directory, p)):
                errors.append(f"{directory}/{name}: piece {p} missing")
    return errors


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fsi", required=True)
    p.add_argument("--mpirun", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--workdir", required=True)
    p.add_argument("--solver", required=True, choices=["Amesos", "CG-AMG"])
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    p.add_argument("--reference", help="the reference's solver, on one rank")
    p.add_argument("--columns", nargs="+")
    p.add_argument("--rtol", type=float, default=1e-9)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--restart-at", type=float)
    a = p.parse_args()
    os.makedirs(a.workdir, exist_ok=True)

    runs = [(n, a.solver, f"np{n}") for n in a.ranks]
    if a.reference:
        runs.insert(0, (1, a.reference, "reference"))
    errors, results = [], []
    for n, solver, name in runs:
        out, status, lines = run(a, n, solver, name)
        if status != 0 or lines:
            errors.append(f"{name} ({solver} on {n} ranks): exit {status}, stderr: "
                          + " | ".join(lines[:3]))
            continue
        results.append((n, solver, name, out, history(out)))
    if errors:
        print("\n".join(errors))
        return 1

    ref_n, ref_solver, ref_name, _, ref = results[0]
    columns = a.columns or [c for c in ref if c in SOLID_COLUMNS or c.endswith(("_ux", "_uy"))]
    for c in columns:
        if c not in ref:
            errors.append(f"{ref_name}: no column {c} in history.h5")
        elif c.endswith(("_ux", "_uy")) and np.max(np.abs(ref[c])) < 1e-6:
            errors.append(f"{ref_name}: {c} stays below 1e-6 m: the case does not test much")
    for n, solver, name, out, h in results:
        with open(os.path.join(out, "log.txt")) as f:
            log = f.read()
        if solver == a.solver:
            want = f"distributed over {n} MPI ranks"
            if want not in log:
                errors.append(f"{name}: log.txt does not say '{want}'")
            errors += check_pieces(out, n)
        if name == ref_name:
            continue
        print(f"{name} ({solver}, {n} ranks) against {ref_name} ({ref_solver}, {ref_n} rank):")
        for c in columns:
            if c not in h or h[c].shape != ref[c].shape:
                errors.append(f"{name}: column {c} missing or of another length")
                continue
            scale = max(np.max(np.abs(ref[c])), 1e-300)
            diff = np.max(np.abs(h[c] - ref[c])) / scale
            print(f"  {c:<20} max |difference| / max |reference| = {diff:.2e}")
            if not diff <= a.rtol:
                errors.append(f"{name}: {c} differs by {diff:.3e} of its largest magnitude "
                              f"(> {a.rtol:g})")
    if a.restart_at is not None:
        n, name = a.ranks[-1], "restarted"
        stop = ["--set", f"Simulation/End time={a.restart_at:g}"]
        _, status, lines = run(a, n, a.solver, name, stop)
        if status != 0 or lines:
            errors.append(f"{name} to {a.restart_at:g} s: exit {status}, " + " | ".join(lines[:3]))
        _, status, lines = run(a, n + 1, a.solver, name, ["--restart"])
        if status != 2 or len(lines) != 1 or f"distributed over {n} MPI ranks" not in lines[0]:
            errors.append(f"{name} on {n + 1} ranks: exit {status} (want 2), stderr: "
                          + " | ".join(lines[:3]))
        out, status, lines = run(a, n, a.solver, name, ["--restart"])
        if status != 0 or lines:
            errors.append(f"{name} on {n} ranks: exit {status}, " + " | ".join(lines[:3]))
        else:
            h = history(out)
            ref = next(r[4] for r in results if r[0] == n and r[1] == a.solver)
            print(f"restarted at {a.restart_at:g} s on {n} ranks against the run without:")
            for c in columns:
                scale = max(np.max(np.abs(ref[c])), 1e-300)
                diff = (np.max(np.abs(h[c] - ref[c])) / scale if h[c].shape == ref[c].shape
                        else np.inf)
                print(f"  {c:<20} max |difference| / max |reference| = {diff:.2e}")
                if not diff <= a.rtol:
                    errors.append(f"{name}: {c} differs by {diff:.3e} (> {a.rtol:g})")
    if errors:
        print("\n".join(errors))
        return 1
    print(f"OK: {len(results)} runs, columns {', '.join(columns)} within {a.rtol:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
