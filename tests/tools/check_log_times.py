#!/usr/bin/python3
"""Checks the last line of a run's log.txt, where the wall time went:

    time: fluid F s (interactions a %, ...), solid S s, output O s, other X s

    check_log_times.py OUTPUT_DIR [--fluid] [--solid] [--max-other FRACTION]
                       [--failed]

The line must follow the 'wall time: W s' line; the listed parts must be
there, the fluid's phase shares must add up to 100 %, and the parts
(fluid + solid + output + other) must add up to W, with 'other' at most
FRACTION of W (default 0.05): the accounting misses nothing big.
With --failed (a run that stopped on a solver failure, which has no 'wall
time' line) the time line must come right before the 'error:' line, with
the listed parts and the shares adding up to 100 %.
"""
import argparse
import os
import re
import sys


def parse_parts(line):
    return {k: float(v) for k, v in re.findall(r"\b(fluid|solid|output|other) ([0-9.]+) s", line)}


def check_parts(line, a):
    """The parts asked for are there; the fluid's phase shares add up to 100 %."""
    parts = parse_parts(line)
    ok = True
    for k, want in (("fluid", a.fluid), ("solid", a.solid)):
        if want and k not in parts:
            print(f"no '{k}' part")
            ok = False
    if a.fluid and "fluid" in parts:
        shares = [float(x) for x in re.findall(r"([0-9.]+) %", line)]
        if abs(sum(shares) - 100.0) > 0.5:
            print(f"fluid phase shares add up to {sum(shares):.1f} %, not 100 %")
            ok = False
    return ok


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--fluid", action="store_true")
    p.add_argument("--solid", action="store_true")
    p.add_argument("--max-other", type=float, default=0.05)
    p.add_argument("--failed", action="store_true")
    a = p.parse_args()
    lines = open(os.path.join(a.output, "log.txt")).read().splitlines()
    if a.failed:
        errors = [k for k, l in enumerate(lines) if l.startswith("error:")]
        if not errors or errors[-1] == 0 or not lines[errors[-1] - 1].startswith("time: "):
            print("log.txt has no 'time:' line right before an 'error:' line")
            return 1
        line = lines[errors[-1] - 1]
        print(line)
        ok = check_parts(line, a)
        print("PASSED" if ok else "FAILED")
        return 0 if ok else 1
    wall = [float(m.group(1)) for m in (re.search(r"wall time: ([0-9.eE+-]+) s", l) for l in lines) if m]
    times = [l for l in lines if l.startswith("time: ")]
    if not wall or not times:
        print("log.txt has no 'wall time' line or no 'time:' line")
        return 1
    w, line = wall[-1], times[-1]
    print(line)
    parts = parse_parts(line)
    ok = check_parts(line, a)
    total = sum(parts.values())
    # Each part is printed to 0.1 s.
    if abs(total - w) > 0.05 * len(parts) + 1e-3 * w:
        print(f"the parts add up to {total:.1f} s, the wall time is {w:.1f} s")
        ok = False
    if parts.get("other", 0.0) > a.max_other * w:
        print(f"'other' is {parts.get('other', 0.0):.1f} s of {w:.1f} s (allowed {100 * a.max_other:.0f} %)")
        ok = False
    print("PASSED" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
