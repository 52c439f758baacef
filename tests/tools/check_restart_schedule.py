#!/usr/bin/env python3
"""A restart that changes an output interval: the new one applies from the
checkpoint's time on. Runs CASE to --t1 with a history row every --every1 s
and a checkpoint at the end, restarts it to --t2 with a row every --every2 s,
and checks that the rows after t1 come at the multiples of every2 (the old
schedule would have gone on at every1)."""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, OMP_WAIT_POLICY="PASSIVE"))
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()[-300:]}")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("fsi")
    ap.add_argument("prm")
    ap.add_argument("out")
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--t2", type=float, required=True)
    ap.add_argument("--every1", type=float, required=True)
    ap.add_argument("--every2", type=float, required=True)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    base = [a.fsi, a.prm, "--output", a.out, "--set", "Output/Progress interval=0",
            "--set", "Output/Write fields=false", "--set", f"Output/Checkpoint interval={a.t1}"]
    run(base + ["--set", f"Simulation/End time={a.t1}",
                "--set", f"Output/History interval={a.every1}"])
    run(base + ["--set", f"Simulation/End time={a.t2}",
                "--set", f"Output/History interval={a.every2}", "--restart"])
    t = np.genfromtxt(os.path.join(a.out, "history.csv"), delimiter=",", names=True)["time"]
    after = t[t > a.t1 * (1 + 1e-9)]
    expected = np.arange(a.t1 + a.every2, a.t2 + 0.5 * a.every2, a.every2)
    print(f"rows after t1 = {a.t1}: {len(after)} ({after[:3]} ... {after[-1:]}); "
          f"expected {len(expected)} at multiples of {a.every2}")
    ok = len(after) == len(expected) and np.allclose(after, expected, rtol=0, atol=1e-9)
    before = t[t <= a.t1 * (1 + 1e-9)]
    ok = ok and np.allclose(np.diff(before), a.every1, rtol=0, atol=1e-9)
    print("ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
