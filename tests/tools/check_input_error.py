#!/usr/bin/python3
"""A malformed case must be refused cleanly.

Runs `fsi CASE.prm` twice in a fresh work folder: once with --output pointing to a
folder that does not exist, once to an existing folder holding a marker file.
Both runs must exit with status 2, print exactly one line on stderr that starts
with 'fsi: error: ' and matches REGEX, create nothing and touch nothing.
With --own-output, the case's own Output/Directory is used (one run). With
--launcher (e.g. "mpirun -q -np 2"), fsi runs under it.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys


def run(cmd, cwd):
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    return r.returncode, r.stderr


def check(rc, err, regex):
    lines = err.splitlines()
    ok = rc == 2 and len(lines) == 1 and lines[0].startswith("fsi: error: ") \
        and re.search(regex, lines[0]) is not None
    print(f"exit status {rc}, stderr: {err!r}")
    if not ok:
        print(f"expected exit status 2 and one line 'fsi: error: ...' matching {regex!r}")
    return ok


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fsi", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--regex", required=True)
    p.add_argument("--workdir", required=True)
    p.add_argument("--own-output", action="store_true")
    p.add_argument("--launcher", default="", help="command line prefix, e.g. 'mpirun -q -np 2'")
    p.add_argument("extra", nargs="*")
    a = p.parse_args()
    a.fsi = shlex.split(a.launcher) + [a.fsi]
    shutil.rmtree(a.workdir, ignore_errors=True)
    os.makedirs(a.workdir)
    ok = True
    if a.own_output:
        before = set(os.listdir(a.workdir))
        rc, err = run(a.fsi + [a.prm] + a.extra, a.workdir)
        ok = check(rc, err, a.regex)
        if set(os.listdir(a.workdir)) != before:
            print("the work folder changed:", sorted(set(os.listdir(a.workdir)) - before))
            ok = False
    else:
        rc, err = run(a.fsi + [a.prm, "--output", "new_output"] + a.extra, a.workdir)
        ok = check(rc, err, a.regex) and ok
        if os.path.exists(os.path.join(a.workdir, "new_output")):
            print("the output directory was created")
            ok = False
        existing = os.path.join(a.workdir, "existing_output")
        os.makedirs(existing)
        with open(os.path.join(existing, "marker.txt"), "w") as f:
            f.write("marker\n")
        rc, err = run(a.fsi + [a.prm, "--output", "existing_output"] + a.extra, a.workdir)
        ok = check(rc, err, a.regex) and ok
        if sorted(os.listdir(existing)) != ["marker.txt"]:
            print("the existing output directory was touched:", sorted(os.listdir(existing)))
            ok = False
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
