#!/usr/bin/python3
"""The coupling-instability warning (issue 17 C, the paper's section 5) in a
run's log.txt.

  check_instability_warning.py DIR --expect warn|none

--expect warn: exactly one 'warning: the coupling looks unstable at t = T s'
line, and if the run then failed ('error: step N, t = T2 s: ...'), T < T2.
--expect none: no such line, and the run reached its end (no 'error:')."""
import argparse
import os
import re
import sys


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--expect", choices=["warn", "none"], required=True)
    a = p.parse_args()
    log = open(os.path.join(a.dir, "log.txt")).read().splitlines()
    warnings = [l for l in log if l.startswith("warning: the coupling looks unstable")]
    errors = [l for l in log if l.startswith("error: ")]
    print(f"{a.dir}/log.txt: {len(warnings)} instability warning(s), {len(errors)} error(s)")
    for l in warnings + errors:
        print("  " + l[:300])
    ok = True
    if a.expect == "none":
        ok = not warnings and not errors
    else:
        ok = len(warnings) == 1
        if ok and errors:
            t_warn = float(re.search(r"at t = ([0-9.eE+-]+) s", warnings[0]).group(1))
            m = re.search(r"error: step \d+, t = ([0-9.eE+-]+) s", errors[-1])
            ok = m is not None and t_warn < float(m.group(1))
            print(f"warning at t = {t_warn} s, failure at t = {m.group(1) if m else '?'} s")
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
