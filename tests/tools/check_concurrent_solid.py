#!/usr/bin/python3
"""The concurrent solid (Coupling/Concurrent solid) changes where the solid's
step runs, never the results: run a coupled case three ways and require the
same history.csv, byte for byte, and the mode each run's log.txt reports.

  A  Concurrent solid = false, OMP_NUM_THREADS = cores: "after the fluid's"
  B  Concurrent solid = true,  OMP_NUM_THREADS = cores: "on a fluid thread"
     (every core runs a fluid thread, so one of them takes the solid)
  C  Concurrent solid = true,  OMP_NUM_THREADS = 1: "own thread"
     (a core to spare)

With one core, B and C have nothing to overlap and must report "after the
fluid's". Exit 0 if all holds, 1 with one line per failure otherwise.
"""
import argparse
import os
import sys

from fsi_runs import run_fsi


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fsi", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--cores", type=int, default=os.cpu_count())
    a = ap.parse_args()

    spare = a.cores > 1
    runs = [("A", a.cores, False, "solid step after the fluid's"),
            ("B", a.cores, True,
             "solid step concurrent (on a fluid thread)" if spare else "solid step after the fluid's"),
            ("C", 1, True,
             "solid step concurrent (own thread)" if spare else "solid step after the fluid's")]
    failures = []
    reference = None
    for name, threads, concurrent, mode in runs:
        concurrent_set = "Coupling/Concurrent solid=" + ("true" if concurrent else "false")
        history, log = run_fsi(a.fsi, a.prm, os.path.join(a.out, name), a.set + [concurrent_set],
                               threads)
        if mode not in log:
            failures.append(f"run {name} ({threads} thread(s), concurrent={concurrent}): "
                            f"log.txt does not say '{mode}'")
        if reference is None:
            reference = history
            if history.count(b"\n") < 3:
                failures.append(f"run {name}: history.csv has fewer than two rows")
        elif history != reference:
            failures.append(f"run {name}: history.csv differs from run A's")
        rows = history.count(b"\n") - 1
        print(f"run {name}: {threads} thread(s), concurrent={concurrent}, "
              f"{rows} history rows, '{mode}'")
    for f in failures:
        print("check_concurrent_solid: FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
