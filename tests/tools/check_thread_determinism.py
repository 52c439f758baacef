#!/usr/bin/python3
"""history.csv of a fluid run is bit-identical with 1 and 2 OpenMP threads.

    check_thread_determinism.py FSI CASE.prm OUTDIR [--set ...]...
"""
import os
import sys

from fsi_runs import run_fsi


def main():
    fsi, prm, out = sys.argv[1:4]
    extra = sys.argv[4:]
    sets = [extra[k + 1] for k in range(0, len(extra) - 1, 2) if extra[k] == "--set"]
    histories = [run_fsi(fsi, prm, os.path.join(out, f"threads{t}"), sets, t)[0] for t in (1, 2)]
    same = histories[0] == histories[1]
    rows = histories[0].count(b"\n") - 1
    print(f"history.csv with 1 and 2 threads ({rows} rows): {'identical' if same else 'DIFFERENT'}")
    print("PASSED" if same else "FAILED")
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
