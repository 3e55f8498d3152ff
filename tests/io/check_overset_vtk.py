#!/usr/bin/python3
"""A flow run on overset grids, its VTK output read back with VTK's own readers: the iblank
field against the connectivity the run exported (overset/receptors.csv, overset/orphans.csv).

Usage: check_overset_vtk.py RUN_DIR   (a `carena run` output folder of a case whose grids do not
move, so that the connectivity written at the start holds for the fields written at the end)

Checks, for the last fields_*.vtm of fields.pvd: every block carries an iblank point array of
values 1, 0, -1 only; every exported receptor and orphan is -1 at its (i, j, k), and the -1
points are exactly those; some points are holes (0), and none of them is a receptor; every
cell touching a hole is hidden (vtkGhostType), every other cell visible.

Exit codes: 0 pass, 1 fail, 77 skip (VTK's Python modules are not importable).
"""
import csv
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader
except ImportError as error:
    print(f"skipped: VTK for Python is not importable ({error})")
    sys.exit(77)


def fringe_points(path):
    """{(block, i, j, k)} of a receptors.csv or orphans.csv (block, kind, i, j, k, ...)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return {(int(r[0]), int(r[2]), int(r[3]), int(r[4])) for r in rows[1:] if r}


def main(run):
    failures = []
    needed = [os.path.join(run, "fields.pvd"), os.path.join(run, "overset", "receptors.csv"),
              os.path.join(run, "overset", "orphans.csv")]
    missing = [p for p in needed if not os.path.exists(p)]
    if missing:
        print("FAIL: missing " + ", ".join(missing))
        return 1
    entries = ET.parse(needed[0]).getroot().findall("./Collection/DataSet")
    if not entries:
        print(f"FAIL: {needed[0]} lists no output")
        return 1
    last = entries[-1].get("file")
    vtm = ET.parse(os.path.join(run, last)).getroot()
    blocks = sorted(vtm.findall(".//DataSet"), key=lambda d: int(d.get("index")))
    fringe = fringe_points(needed[1])
    orphans = fringe_points(needed[2])
    if not fringe:
        failures.append("overset/receptors.csv lists no receptor")
    minus, holes, hole_receptors = set(), 0, 0
    for b, entry in enumerate(blocks):
        reader = vtkXMLStructuredGridReader()
        reader.SetFileName(os.path.join(run, entry.get("file")))
        reader.Update()
        grid = reader.GetOutput()
        ni, nj, nk = grid.GetDimensions()
        ib = grid.GetPointData().GetArray("iblank")
        if ib is None:
            failures.append(f"block {b} ({entry.get('name')}): no iblank array")
            continue
        if ib.GetDataTypeAsString() != "int":
            failures.append(f"block {b}: iblank is {ib.GetDataTypeAsString()}, not Int32")
        values = [int(ib.GetValue(m)) for m in range(grid.GetNumberOfPoints())]
        if set(values) - {1, 0, -1}:
            failures.append(f"block {b}: iblank values {sorted(set(values))}")
        for m, v in enumerate(values):
            ijk = (b, m % ni, m // ni % nj, m // (ni * nj))
            if v == -1:
                minus.add(ijk)
            elif v == 0:
                holes += 1
                hole_receptors += ijk in fringe
        if grid.GetPointData().GetArray(vtkDataSetAttributes.GhostArrayName()) is None:
            failures.append(f"block {b}: no vtkGhostType array")
            continue
        ci, cj, ck = max(ni - 1, 1), max(nj - 1, 1), max(nk - 1, 1)
        wrong = 0
        for cell in range(ci * cj * ck):
            a, c, d = cell % ci, cell // ci % cj, cell // (ci * cj)
            corners = [(a + da) + ni * ((c + db) + nj * (d + dc))
                       for da in range(min(2, ni)) for db in range(min(2, nj))
                       for dc in range(min(2, nk))]
            touches = any(values[q] == 0 for q in corners)
            wrong += grid.IsCellVisible(cell) == touches
        if wrong:
            failures.append(f"block {b}: {wrong} cells with the wrong visibility")
    if minus != fringe | orphans:
        failures.append(f"iblank -1 at {len(minus)} points, the exported receptors and orphans "
                        f"are {len(fringe | orphans)} ({len(minus - fringe - orphans)} not "
                        f"exported, {len(fringe - minus)} receptors not -1)")
    if holes == 0:
        failures.append("no hole (iblank 0) in the output")
    if hole_receptors:
        failures.append(f"{hole_receptors} exported receptors are holes in the output")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(blocks)} blocks, {len(minus)} fringe points, {holes} holes: "
          f"{'ok' if not failures else 'failed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
