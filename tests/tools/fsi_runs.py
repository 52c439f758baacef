"""Running fsi from the test tools: one run with a given OpenMP thread count,
its history.csv (bytes) and log.txt back."""
import os
import shutil
import subprocess
import sys


def run_fsi(fsi, prm, out, sets=(), threads=None):
    """Run `fsi prm --output out --set s...` (no progress line, no field
    output) with OMP_NUM_THREADS = threads if given and passive waiting (ctest
    runs two tests at once). Exits the tool with a message if fsi fails.
    Returns (history.csv as bytes, log.txt as text)."""
    shutil.rmtree(out, ignore_errors=True)
    cmd = [fsi, prm, "--output", out, "--set", "Output/Progress interval=0",
           "--set", "Output/Write fields=false"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    if threads is not None:
        env["OMP_NUM_THREADS"] = str(threads)
    r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        last = r.stderr.strip().splitlines()[-1:] or [""]
        sys.exit(f"{out}: fsi exited {r.returncode} ({threads} thread(s)): {last[0]}")
    with open(os.path.join(out, "history.csv"), "rb") as f:
        history = f.read()
    with open(os.path.join(out, "log.txt")) as f:
        log = f.read()
    return history, log
