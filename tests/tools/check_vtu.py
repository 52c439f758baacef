#!/usr/bin/python3
"""The PVD/VTU series of a run is well-formed XML that ParaView can read:
the .pvd lists increasing times and existing files; each .vtu is a VTK
UnstructuredGrid with points, cells and the named point/cell arrays, whose
(compressed, base64) payload meshio decodes into finite values, one per point
or cell.

    check_vtu.py OUTPUT_DIR SERIES.pvd ARRAY [ARRAY...] [--same-times-as OTHER.pvd]

With --same-times-as, OTHER.pvd (in the same directory) must list the same
times (a coupled run's solid and particle series, shown together in ParaView).
"""
import os
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np


def decoded_problems(f, arrays, n_pts, n_cells):
    """What is wrong with the named arrays as meshio decodes them (empty if nothing)."""
    try:
        m = meshio.read(f)
    except Exception as e:  # meshio raises several types for a bad payload
        return [f"meshio cannot read it: {e}"]
    problems = []
    if len(m.points) != n_pts or not np.all(np.isfinite(m.points)):
        problems.append(f"points: {len(m.points)} decoded, finite {np.all(np.isfinite(m.points))}")
    for a in arrays:
        if a in m.point_data:
            values, n = m.point_data[a], n_pts
        elif a in m.cell_data and len(m.cell_data[a]) > 0:
            values, n = np.concatenate(m.cell_data[a]), n_cells
        else:
            problems.append(f"{a}: not decoded")
            continue
        if len(values) != n or not np.all(np.isfinite(values)):
            problems.append(f"{a}: {len(values)} values for {n}, finite {np.all(np.isfinite(values))}")
    return problems


def main():
    args = sys.argv[1:]
    other = None
    if "--same-times-as" in args:
        k = args.index("--same-times-as")
        other = args[k + 1]
        del args[k:k + 2]
    out, pvd, arrays = args[0], args[1], args[2:]
    root = ET.parse(os.path.join(out, pvd)).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "Collection", "not a VTK collection"
    sets = root.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    ok = len(sets) >= 2 and all(b > a for a, b in zip(times, times[1:]))
    print(f"{pvd}: {len(sets)} data sets, times {times[0]} .. {times[-1]}, increasing: {ok}")
    for d in sets:
        f = os.path.join(out, d.get("file"))
        v = ET.parse(f).getroot()
        grid = v.find("UnstructuredGrid")
        piece = grid.find("Piece")
        names = {a.get("Name") for a in piece.iter("DataArray")}
        n_pts, n_cells = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells"))
        missing = [a for a in arrays if a not in names]
        if v.get("type") != "UnstructuredGrid" or n_pts == 0 or n_cells == 0 or missing:
            print(f"{f}: type {v.get('type')}, {n_pts} points, {n_cells} cells, missing {missing}")
            ok = False
            continue
        problems = decoded_problems(f, arrays, n_pts, n_cells)
        if problems:
            print(f"{f}: " + "; ".join(problems))
            ok = False
    if other is not None:
        o = ET.parse(os.path.join(out, other)).getroot().find("Collection").findall("DataSet")
        other_times = [float(d.get("timestep")) for d in o]
        same = other_times == times
        print(f"{other}: {len(other_times)} data sets, same times as {pvd}: {same}")
        ok = ok and same
    print("PASSED" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
