#!/usr/bin/python3
"""Runs one fsi case in a fresh output folder, then the listed history checks.

    run_case.py --fsi BIN --prm CASE.prm --out DIR [--set "A/B=v"]... \
                [--check "SUBCOMMAND ARGS..."]...

Each --check is a check_history.py command line without the history file,
which is DIR/history.csv. Exit 0 only if the run and every check pass.
In --set values, "<sc>" stands for ";" (CMake lists cannot carry it).
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def inside_check(history):
    """No fluid particle inside a body in any row (coupled runs: the column
    particles_inside_bodies, issue 35). True if the column is absent."""
    with open(history) as f:
        header = f.readline().strip().split(",")
        if "particles_inside_bodies" not in header:
            return True
        k = header.index("particles_inside_bodies")
        rows = [line.split(",") for line in f if line.strip()]
    bad = [(float(r[0]), float(r[k])) for r in rows if float(r[k]) > 0.]
    if not bad:
        print("check: particles_inside_bodies is 0 in every row")
        return True
    print(f"check FAILED: particles inside a body in {len(bad)} of {len(rows)} rows "
          f"(first at t = {bad[0][0]:g} s, at most {max(n for _, n in bad):g})")
    return False


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--check", action="append", default=[])
    a = p.parse_args()

    shutil.rmtree(a.out, ignore_errors=True)
    cmd = [a.fsi, a.prm, "--output", a.out, "--set", "Output/Progress interval=10"]
    for s in a.set:
        cmd += ["--set", s.replace("<sc>", ";")]
    print("run:", " ".join(shlex.quote(c) for c in cmd), flush=True)
    r = subprocess.run(cmd)
    if r.returncode != 0:
        print(f"fsi exited with status {r.returncode}")
        sys.exit(1)
    history = os.path.join(a.out, "history.csv")
    ok = inside_check(history)
    for c in a.check:
        args = shlex.split(c)
        cmd = ["/usr/bin/python3", os.path.join(HERE, "check_history.py"), args[0], history] + args[1:]
        print("check:", " ".join(shlex.quote(x) for x in cmd[2:]), flush=True)
        ok = subprocess.run(cmd).returncode == 0 and ok
    print("all checks passed" if ok else "a check FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
