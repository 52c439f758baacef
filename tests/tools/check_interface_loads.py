#!/usr/bin/python3
"""Checks interface_loads.csv (Output/Interface loads) against history.csv:

    check_interface_loads.py OUTPUT_DIR [--every-step]

At every history time the panel loads must add up to the history's Fx, Fy,
and their moments at the panel mid points to its Mz. With --every-step (a
run with History interval = 0) the impulse columns must grow by F dt from
one row to the next and start at zero, so that (I(t2) - I(t1)) / (t2 - t1)
is the mean load over [t1, t2]. Tolerances: the files' 10 significant
digits, relative to the size of the loads.
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_history import read_history  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("output")
    p.add_argument("--every-step", action="store_true")
    a = p.parse_args()
    columns = read_history(os.path.join(a.output, "history.csv"))
    history = [{k: float(v[i]) for k, v in columns.items()} for i in range(len(columns["time"]))]
    panels = defaultdict(list)   # time -> rows, in file order
    times = []
    with open(os.path.join(a.output, "interface_loads.csv")) as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != ["time", "part", "panel", "x", "y", "Fx", "Fy", "Ix", "Iy",
                                 "W_bf", "W_bounce", "W_ghost_force", "W_fb"]:
            print(f"unexpected header {reader.fieldnames}")
            return 1
        for r in reader:
            t = float(r["time"])
            if not times or times[-1] != t:
                times.append(t)
            panels[t].append({k: (r[k] if k == "part" else float(r[k])) for k in r})
    if len(times) != len(history):
        print(f"{len(times)} times in interface_loads.csv, {len(history)} rows in history.csv")
        return 1
    scale = max(max(abs(h["Fx"]), abs(h["Fy"])) for h in history)
    if not scale > 0.0:
        print("the fluid never loads the structure: nothing to check")
        return 1
    ok = True
    worst_f = worst_m = worst_i = 0.0
    for h, t in zip(history, times):
        if abs(h["time"] - t) > 1e-9 * max(1.0, abs(t)):
            print(f"history time {h['time']} against {t}")
            return 1
        rows = panels[t]
        fx = sum(r["Fx"] for r in rows)
        fy = sum(r["Fy"] for r in rows)
        mz = sum(r["x"] * r["Fy"] - r["y"] * r["Fx"] for r in rows)
        worst_f = max(worst_f, abs(fx - h["Fx"]) / scale, abs(fy - h["Fy"]) / scale)
        worst_m = max(worst_m, abs(mz - h["Mz"]) / scale)   # lever arms are O(0.1 m)
    print(f"max |sum F - (Fx, Fy)| / max |F| = {worst_f:.2e}, "
          f"max |sum x × F - Mz| / max |F| = {worst_m:.2e} m")
    if worst_f > 1e-8 or worst_m > 1e-8:
        ok = False
    escale = max(abs(h["E_fluid_body"]) for h in history)
    worst_bf = max(abs(sum(r["W_bf"] for r in panels[t]) - h["E_body_fluid_wet"])
                   for h, t in zip(history, times)) / escale
    worst_fb = max(abs(sum(r["W_fb"] for r in panels[t]) - h["E_fluid_body"])
                   for h, t in zip(history, times)) / escale
    print(f"max |sum W_bf - E_body_fluid_wet| / max |E_fluid_body| = {worst_bf:.2e}, "
          f"max |sum W_fb - E_fluid_body| / max |E_fluid_body| = {worst_fb:.2e}")
    if worst_bf > 1e-8 or worst_fb > 1e-3:
        ok = False
    if a.every_step:
        first = panels[times[0]]
        if any(r["Ix"] != 0.0 or r["Iy"] != 0.0 for r in first):
            print("the impulse does not start at zero")
            ok = False
        iscale = scale * (times[-1] - times[0])
        for t0, t1 in zip(times, times[1:]):
            for r0, r1 in zip(panels[t0], panels[t1]):
                for c in ("x", "y"):
                    d = r1["I" + c] - r0["I" + c] - r1["F" + c] * (t1 - t0)
                    worst_i = max(worst_i, abs(d) / iscale)
        print(f"max |dI - F dt| / (max |F| T) = {worst_i:.2e}")
        if worst_i > 1e-8:
            ok = False
    print("PASSED" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
