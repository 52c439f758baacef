#!/usr/bin/python3
"""Ctrl-C keeps what was written: start a long run, send SIGINT after a few
seconds, expect exit status 130, a history.csv with rows ending before the end
time and each time once (a row every step), a history.h5, the PVD file and the
message on stderr."""
import os
import shutil
import signal
import subprocess
import sys
import time


def main():
    fsi, prm, out = sys.argv[1:4]
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([fsi, prm, "--output", out, "--set", "Simulation/End time=100",
                          "--set", "Output/Progress interval=0.5",
                          "--set", "Output/History interval=0"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(4.0)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    ok = p.returncode == 130
    print(f"exit status {p.returncode} (expected 130); stderr tail: {err[-300:]!r}")
    rows = open(os.path.join(out, "history.csv")).read().splitlines()
    last_t = float(rows[-1].split(",")[0])
    print(f"history.csv: {len(rows) - 1} rows, last time {last_t}")
    ok = ok and len(rows) > 2 and last_t < 100.0
    # A row every step: the row of the step the signal ended is not written twice.
    times = [float(r.split(",")[0]) for r in rows[1:]]
    repeated = sum(1 for a, b in zip(times, times[1:]) if b <= a)
    print(f"rows whose time does not increase: {repeated}")
    ok = ok and repeated == 0
    for f in ("history.h5", "solid.pvd", "used_parameters.prm", "log.txt"):
        exists = os.path.exists(os.path.join(out, f))
        print(f"{f}: {'present' if exists else 'MISSING'}")
        ok = ok and exists
    ok = ok and "interrupted" in err
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
