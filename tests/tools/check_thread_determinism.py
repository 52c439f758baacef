#!/usr/bin/python3
"""history.csv of a fluid run is bit-identical with 1 and 2 OpenMP threads.

    check_thread_determinism.py FSI CASE.prm OUTDIR [--set ...]...
"""
import filecmp
import os
import shutil
import subprocess
import sys


def main():
    fsi, prm, out = sys.argv[1:4]
    extra = sys.argv[4:]
    paths = []
    for threads in ("1", "2"):
        d = os.path.join(out, f"threads{threads}")
        shutil.rmtree(d, ignore_errors=True)
        env = dict(os.environ, OMP_NUM_THREADS=threads, OMP_WAIT_POLICY="PASSIVE")
        r = subprocess.run([fsi, prm, "--output", d, "--set", "Output/Progress interval=0",
                            "--set", "Output/Write fields=false"] + extra,
                           env=env, stdout=subprocess.DEVNULL)
        if r.returncode != 0:
            print(f"fsi failed with {threads} thread(s)")
            sys.exit(1)
        paths.append(os.path.join(d, "history.csv"))
    same = filecmp.cmp(paths[0], paths[1], shallow=False)
    rows = sum(1 for _ in open(paths[0])) - 1
    print(f"history.csv with 1 and 2 threads ({rows} rows): {'identical' if same else 'DIFFERENT'}")
    print("PASSED" if same else "FAILED")
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
