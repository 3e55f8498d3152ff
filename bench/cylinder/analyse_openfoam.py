#!/usr/bin/python3
"""St, mean Cd and lift amplitude of an OpenFOAM forceCoeffs history, by the method carena's
summary uses (forces::analyse_shedding): samples from `average_from` on, the period from the
upward crossings of the mean lift, the time-weighted mean drag and half the lift range over the
whole cycles between the first and the last crossing.

usage: analyse_openfoam.py coefficient.dat AVERAGE_FROM  -> JSON on stdout
"""
import json
import sys


def read_coefficients(path):
    """(t, Cd, Cl) of an OpenFOAM forceCoeffs coefficient.dat."""
    names, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                cols = line[1:].split()
                if cols and cols[0] == "Time":
                    names = cols
                continue
            if line.strip():
                rows.append([float(v) for v in line.split()])
    if names is None:
        raise SystemExit("%s: no '# Time ...' header line naming the columns" % path)
    it, idd, il = names.index("Time"), names.index("Cd"), names.index("Cl")
    return [r[it] for r in rows], [r[idd] for r in rows], [r[il] for r in rows]


def shedding(t, cd, cl, t0, where="history"):
    """St, time-weighted mean Cd and lift amplitude over the whole lift cycles after t0."""
    keep = [n for n in range(len(t)) if t[n] >= t0]
    t = [t[n] for n in keep]
    cd = [cd[n] for n in keep]
    cl = [cl[n] for n in keep]
    mean = sum(cl) / len(cl)
    up, at = [], []
    for n in range(1, len(cl)):
        a, b = cl[n - 1] - mean, cl[n] - mean
        if a < 0.0 <= b:
            up.append(t[n - 1] + (t[n] - t[n - 1]) * (-a) / (b - a))
            at.append(n)
    if len(up) < 3:
        raise SystemExit("%s: fewer than three upward lift crossings after t = %g" % (where, t0))
    cycles = len(up) - 1
    period = (up[-1] - up[0]) / cycles
    drag, span = 0.0, 0.0
    lo = hi = cl[at[0]]
    for n in range(at[0], at[-1]):
        h = t[n + 1] - t[n]
        drag += 0.5 * h * (cd[n] + cd[n + 1])
        span += h
        lo, hi = min(lo, cl[n]), max(hi, cl[n])
    return {"strouhal": 1.0 / period, "mean_cd": drag / span, "lift_amplitude": 0.5 * (hi - lo),
            "cycles": cycles}


def main():
    path, t0 = sys.argv[1], float(sys.argv[2])
    t, cd, cl = read_coefficients(path)
    json.dump(shedding(t, cd, cl, t0, path), sys.stdout)


if __name__ == "__main__":
    main()
