#!/usr/bin/python3
"""A checkpoint written on N1 MPI ranks, restarted on N2, gives one rank's run.

    check_mpi_restart.py --fsi BIN --mpirun MPIRUN --prm CASE.prm --workdir DIR \
                         --end1 T1 --end2 T2 [--first N1] [--second N2] [--set "A/B=v"]...

1. One rank runs to T1 (a checkpoint at the end) in DIR/one, N1 ranks in
   DIR/many. The two checkpoints must hold the same fluid, solid and history
   datasets, value for value: a checkpoint holds every particle in gid order,
   so it does not depend on the number of ranks (doc/theory/parallel.md 6.3).
2. Both restart with End time T2, one rank and N2 ranks. The two history.csv
   must be byte-identical, and so must every dataset of history.h5.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

from check_mpi_run import fsi_command


def fsi(a, n, out, end, restart=False):
    cmd = fsi_command(a, n, out, [f"Simulation/End time={end}"])
    if restart:
        cmd.append("--restart")
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(f"np {n}{' --restart' if restart else ''} to {end} s: exit status {r.returncode}")
    if r.returncode != 0:
        print(r.stderr)
    return r.returncode == 0


def datasets(path):
    """Every dataset of an HDF5 file under fluid/, solid/, coupling/, history/."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name.split("/")[0] in (
                    "fluid", "solid", "coupling", "history"):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--mpirun", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--workdir", required=True)
    p.add_argument("--end1", required=True)
    p.add_argument("--end2", required=True)
    p.add_argument("--first", type=int, default=3)
    p.add_argument("--second", type=int, default=2)
    p.add_argument("--set", action="append", default=[])
    a = p.parse_args()
    shutil.rmtree(a.workdir, ignore_errors=True)
    os.makedirs(a.workdir)
    one, many = os.path.join(a.workdir, "one"), os.path.join(a.workdir, "many")
    ok = fsi(a, 1, one, a.end1) and fsi(a, a.first, many, a.end1)
    if not ok:
        print("FAILED")
        sys.exit(1)

    c1 = sorted(glob.glob(os.path.join(one, "checkpoints", "*.h5")))
    cn = sorted(glob.glob(os.path.join(many, "checkpoints", "*.h5")))
    if len(c1) != 1 or len(cn) != 1:
        print(f"FAIL: expected one checkpoint each, found {c1} and {cn}")
        sys.exit(1)
    d1, dn = datasets(c1[0]), datasets(cn[0])
    if sorted(d1) != sorted(dn):
        print("FAIL: the checkpoints have other datasets:", sorted(set(d1) ^ set(dn)))
        ok = False
    for name, value in d1.items():
        if name in dn and not np.array_equal(value, dn[name]):
            print(f"FAIL: checkpoint dataset '{name}' differs between np 1 and np {a.first}")
            ok = False
    print(f"checkpoints at {a.end1} s: {len(d1)} datasets compared")

    ok = fsi(a, 1, one, a.end2, True) and fsi(a, a.second, many, a.end2, True) and ok
    if ok:
        with open(os.path.join(one, "history.csv"), "rb") as f, \
                open(os.path.join(many, "history.csv"), "rb") as g:
            x, y = f.read(), g.read()
        if x != y:
            print(f"FAIL: history.csv of np {a.first} + restart on np {a.second} differs from "
                  "np 1's")
            ok = False
        else:
            rows = x.count(b"\n") - 1
            print(f"history.csv identical ({rows} rows)")
        with h5py.File(os.path.join(one, "history.h5"), "r") as f, \
                h5py.File(os.path.join(many, "history.h5"), "r") as g:
            if sorted(f.keys()) != sorted(g.keys()) or not all(
                    np.array_equal(f[k][()], g[k][()]) for k in f.keys()):
                print("FAIL: history.h5 differs")
                ok = False
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
