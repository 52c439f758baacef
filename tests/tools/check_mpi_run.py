#!/usr/bin/python3
"""The driver under mpirun gives the run of one rank (issue 18, label mpi).

    check_mpi_run.py --fsi BIN --mpirun MPIRUN --prm CASE.prm --workdir DIR \
                     [--ranks 1 2 3] [--set "A/B=v"]... [--status S --error REGEX]

Runs `MPIRUN -np N BIN CASE.prm --output DIR/npN` for each N (the first is the
reference, normally 1) and checks, for every other N:
- the exit status (0, or S) is the same, and stderr has no line but the
  progress lines and, with --error, exactly one 'fsi: error: ' line matching
  REGEX (printed once, by rank 0);
- history.csv is byte-identical to the reference's, and every dataset of
  history.h5 holds the same values (the solver's reductions do not depend on
  the number of ranks: doc/theory/parallel.md, section 2);
- the run's own files were written once: used_parameters.prm is the
  reference's (but the output directory), log.txt says how many ranks ran;
- the particles: particles.pvd lists one .pvtu per output time, each .pvtu
  lists N pieces, and the pieces of the last output hold, by particle id, the
  same points and point data as the reference's .vtu;
- a coupled case: interface_loads.csv (if written) is byte-identical, and the
  solid's series (written by rank 0: every rank runs the same solid) is the
  reference's, file by file, but deal.II's time stamp line.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import meshio
import numpy as np

PROGRESS = re.compile(r"^(step \d+ |done: )")


def fsi_command(a, n, out, sets=()):
    """MPIRUN -np N FSI CASE --output OUT, with a.set and then @p sets as --set."""
    cmd = shlex.split(a.mpirun) + ["-q", "--oversubscribe", "-np", str(n), a.fsi, a.prm,
                                   "--output", out]
    for s in list(a.set) + list(sets):
        cmd += ["--set", s]
    return cmd


def run(a, n):
    out = os.path.join(a.workdir, f"np{n}")
    r = subprocess.run(fsi_command(a, n, out), capture_output=True, text=True)
    lines = [line for line in r.stderr.replace("\r", "\n").splitlines()
             if line.strip() and not PROGRESS.match(line)]
    return out, r.returncode, lines


def used_parameters(directory):
    """used_parameters.prm but the output directory (each run has its own)."""
    with open(os.path.join(directory, "used_parameters.prm")) as f:
        return [line for line in f if not re.match(r"\s*set Directory\s*=", line)]


def without_stamp(path):
    """A file's lines but deal.II's 'generated ... on TIME' line."""
    with open(path, "rb") as f:
        return [line for line in f if not line.startswith(b"#This file was generated")]


def series(directory, pvd="particles.pvd"):
    """The files that particles.pvd lists, in order."""
    root = ET.parse(os.path.join(directory, pvd)).getroot()
    return [d.get("file") for d in root.iter("DataSet")]


def particles(directory, name):
    """Points and point data of one output (a .vtu, or a .pvtu's pieces), by id."""
    if name.endswith(".pvtu"):
        root = ET.parse(os.path.join(directory, name)).getroot()
        pieces = [p.get("Source") for p in root.iter("Piece")]
    else:
        pieces = [name]
    points, data = [], {}
    for piece in pieces:
        m = meshio.read(os.path.join(directory, piece))
        points.append(m.points)
        for key, value in m.point_data.items():
            data.setdefault(key, []).append(value)
    points = np.concatenate(points)
    data = {k: np.concatenate(v) for k, v in data.items()}
    order = np.argsort(data["id"].ravel(), kind="stable")
    return pieces, points[order], {k: v[order] for k, v in data.items()}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--mpirun", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--workdir", required=True)
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--status", type=int, default=0)
    p.add_argument("--error", default=None, help="regex of the one error line")
    a = p.parse_args()
    shutil.rmtree(a.workdir, ignore_errors=True)
    os.makedirs(a.workdir)

    ok = True

    def fail(what):
        nonlocal ok
        print("FAIL:", what)
        ok = False

    runs = {}
    for n in a.ranks:
        out, rc, lines = run(a, n)
        runs[n] = out
        print(f"np {n}: exit status {rc}, stderr: {lines}")
        if rc != a.status:
            fail(f"np {n}: exit status {rc}, expected {a.status}")
        errors = [line for line in lines if line.startswith("fsi: error: ")]
        if a.error is None and lines:
            fail(f"np {n}: unexpected stderr lines")
        if a.error is not None and (len(lines) != 1 or len(errors) != 1
                                    or not re.search(a.error, errors[0])):
            fail(f"np {n}: expected one line 'fsi: error: ' matching {a.error!r}")
    if not ok:
        print("FAILED")
        sys.exit(1)

    ref_n = a.ranks[0]
    ref = runs[ref_n]
    with open(os.path.join(ref, "history.csv"), "rb") as f:
        ref_csv = f.read()
    ref_h5 = h5py.File(os.path.join(ref, "history.h5"), "r")
    ref_prm = used_parameters(ref)
    ref_series = series(ref)
    rows = ref_csv.count(b"\n") - 1
    print(f"np {ref_n}: {rows} history rows, {len(ref_series)} outputs")
    _, ref_x, ref_data = particles(ref, ref_series[-1])
    for n in a.ranks[1:]:
        out = runs[n]
        with open(os.path.join(out, "history.csv"), "rb") as f:
            if f.read() != ref_csv:
                fail(f"np {n}: history.csv differs from np {ref_n}'s")
        with h5py.File(os.path.join(out, "history.h5"), "r") as h5:
            if sorted(h5.keys()) != sorted(ref_h5.keys()):
                fail(f"np {n}: history.h5 has other datasets")
            for key in ref_h5.keys():
                if key in h5 and not np.array_equal(h5[key][()], ref_h5[key][()]):
                    fail(f"np {n}: history.h5 '{key}' differs")
        if used_parameters(out) != ref_prm:
            fail(f"np {n}: used_parameters.prm differs")
        with open(os.path.join(out, "log.txt")) as f:
            if f" on {n} MPI ranks " not in f.read():
                fail(f"np {n}: log.txt does not say that {n} ranks ran")
        loads = os.path.join(ref, "interface_loads.csv")
        if os.path.exists(loads):
            with open(loads, "rb") as f, open(os.path.join(out, "interface_loads.csv"), "rb") as g:
                if f.read() != g.read():
                    fail(f"np {n}: interface_loads.csv differs from np {ref_n}'s")
        if os.path.exists(os.path.join(ref, "solid.pvd")):
            solid = series(ref, "solid.pvd")
            if series(out, "solid.pvd") != solid:
                fail(f"np {n}: solid.pvd differs from np {ref_n}'s")
            for name in solid:
                if without_stamp(os.path.join(out, name)) != without_stamp(os.path.join(ref, name)):
                    fail(f"np {n}: {name} differs from np {ref_n}'s")
            print(f"np {n}: the solid's {len(solid)} files identical")
        names = series(out)
        if len(names) != len(ref_series) or not all(s.endswith(".pvtu") for s in names):
            fail(f"np {n}: particles.pvd lists {names[:3]}..., expected "
                 f"{len(ref_series)} .pvtu files")
            continue
        pieces, x, data = particles(out, names[-1])
        if len(pieces) != n or not all(os.path.exists(os.path.join(out, s)) for s in pieces):
            fail(f"np {n}: {names[-1]} lists {pieces}, expected {n} pieces that exist")
        if x.shape != ref_x.shape or not np.array_equal(x, ref_x):
            fail(f"np {n}: the particles of {names[-1]} are not np {ref_n}'s")
        for key, value in ref_data.items():
            if key not in data or not np.array_equal(data[key], value):
                fail(f"np {n}: the particles' '{key}' in {names[-1]} is not np {ref_n}'s")
        print(f"np {n}: history.csv and history.h5 identical, {len(x)} particles in "
              f"{len(pieces)} pieces identical")
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
