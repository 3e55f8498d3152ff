#!/usr/bin/python3
"""Cf at x = 0.97 and the plate's drag coefficient of a finished openfoam_plate.py case, as JSON:
the wall shear stress of the last written time (kinematic, so Cf = 2 |tau| / U^2 with U = 1)
interpolated linearly between the plate's face centres (plate_faces.txt), the last Cd of the
forceCoeffs function object.

usage: analyse_openfoam.py CASE_DIR"""
import json
import os
import re
import sys


def last_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"]
    if not times:
        raise SystemExit("analyse_openfoam.py: %s has no written time" % case)
    return max(times, key=float)


def plate_shear(case, time):
    text = open(os.path.join(case, time, "wallShearStress")).read()
    block = text[text.index("plate"):]
    m = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", block)
    n = int(m.group(1))
    vec = re.findall(r"\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)", block[m.end():])
    return [(float(a), float(b), float(c)) for a, b, c in vec[:n]]


def main():
    case = sys.argv[1]
    t = last_time(case)
    xs = [float(v) for v in open(os.path.join(case, "plate_faces.txt")).read().split()]
    cf = [2.0 * (a * a + b * b + c * c) ** 0.5 for a, b, c in plate_shear(case, t)]
    station, value = 0.97, None
    for m in range(len(xs) - 1):
        if xs[m] <= station <= xs[m + 1]:
            w = (station - xs[m]) / (xs[m + 1] - xs[m])
            value = (1.0 - w) * cf[m] + w * cf[m + 1]
    coeffs = os.path.join(case, "postProcessing", "forceCoeffs", "0", "coefficient.dat")
    rows = [l.split() for l in open(coeffs) if l.strip() and not l.startswith("#")]
    history = [(float(r[0]), float(r[1])) for r in rows]  # iteration, Cd
    print(json.dumps({"iterations": int(float(t)), "cf_x097": value, "cd": history[-1][1],
                      "settled_iteration": settled(history)}))


def settled(history, tolerance=1e-4):
    """The first iteration from which Cd stays within `tolerance` (relative) of its last value."""
    last = history[-1][1]
    at = history[-1][0]
    for it, cd in reversed(history):
        if abs(cd - last) > tolerance * abs(last):
            break
        at = it
    return at


if __name__ == "__main__":
    main()
