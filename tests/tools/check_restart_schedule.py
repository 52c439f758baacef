#!/usr/bin/env python3
"""A restart that changes an output interval: the new one applies from the
checkpoint's time on. Runs CASE to --t1 with a history row every --every1 s
and a checkpoint at the end, restarts it to --t2 with a row every --every2 s,
and checks that the rows after t1 come at the multiples of every2 (the old
schedule would have gone on at every1). With --loads-off (a coupled case), the
first run writes interface_loads.csv and the restart turns it off: the file
then ends at the checkpoint's time."""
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
    ap.add_argument("--loads-off", action="store_true")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    base = [a.fsi, a.prm, "--output", a.out, "--set", "Output/Progress interval=0",
            "--set", "Output/Write fields=false", "--set", f"Output/Checkpoint interval={a.t1}"]
    for s in a.set:
        base += ["--set", s]
    loads = ["--set", "Output/Interface loads=true"] if a.loads_off else []
    # To t1 (a checkpoint at its end), then restarted from it to t2.
    run(base + loads + ["--set", f"Simulation/End time={a.t1}",
                        "--set", f"Output/History interval={a.every1}"])
    if a.loads_off:
        # The rows of a run that went beyond the checkpoint, as after a kill.
        with open(os.path.join(a.out, "interface_loads.csv"), "a") as f:
            f.write(f"{a.t2},after the checkpoint\n")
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
    if a.loads_off:
        rows = open(os.path.join(a.out, "interface_loads.csv")).read().splitlines()
        last = float(rows[-1].split(",")[0])
        print(f"interface_loads.csv (off on restart): {len(rows)} lines, last time {last}")
        ok = ok and last <= a.t1 * (1 + 1e-9)
    print("ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
