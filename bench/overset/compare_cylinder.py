#!/usr/bin/python3
"""Gathers bench/overset/cylinder's runs into OUT_DIR/overset-cylinder.json and
OUT_DIR/overset-cylinder.png: for each case, carena's and OpenFOAM's wall time, steps, outer
iterations and force figures, analysed the same way for both codes (bench/cylinder's shedding
analysis for the fixed case; the time-weighted mean drag over t >= AVG_FROM for the towed one).

usage: compare_cylinder.py OUT_DIR [KIND CARENA_WALL OPENFOAM_WALL AVG_FROM]...
"""
import json
import os
import platform
import re
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cylinder"))
from analyse_openfoam import read_coefficients, shedding  # noqa: E402


def carena_forces(path):
    """(t, Cx, Cy) of carena's forces.csv (step, t, 12 force and moment columns, Cx, Cy, Cz)."""
    t, cx, cy = [], [], []
    with open(path) as f:
        next(f)
        for line in f:
            v = line.split(",")
            t.append(float(v[1]))
            cx.append(float(v[14]))
            cy.append(float(v[15]))
    return t, cx, cy


def mean_after(t, c, t0):
    s = w = 0.0
    for n in range(1, len(t)):
        if t[n - 1] >= t0:
            h = t[n] - t[n - 1]
            s += 0.5 * h * (c[n] + c[n - 1])
            w += h
    return s / w


def count(path, prefix):
    with open(path) as f:
        return sum(1 for line in f if line.startswith(prefix))


def main():
    out, args = sys.argv[1], sys.argv[2:]
    if len(args) < 4 or len(args) % 4:
        sys.exit("bench/overset/compare_cylinder.py: expected OUT then (case carena_wall "
                 "openfoam_wall average_from) for each case, got %s" % " ".join(args))
    # the settings each code ran with, read from the first case's run folders (every case of a
    # bench/overset/cylinder run takes the same), not from this environment
    first = args[0]
    fv_path = os.path.join(out, "openfoam-" + first, "system", "fvSolution")
    toml_path = os.path.join(out, "carena-" + first, "case.effective.toml")
    for path in (fv_path, toml_path):
        if not os.path.exists(path):
            sys.exit("bench/overset/compare_cylinder.py: %s missing" % path)
    with open(fv_path) as f:
        fv = f.read()
    found = re.search(r"nOuterCorrectors\s+(\d+);", fv)
    if not found:
        sys.exit("bench/overset/compare_cylinder.py: no nOuterCorrectors in %s" % fv_path)
    outer = int(found.group(1))
    rel = re.search(r"U \{ tolerance 0; relTol ([0-9.eE+-]+); \}", fv)
    control = ("U's initial residual %s of the step's first (then one final iteration)" %
               rel.group(1) if rel else "absolute U 1e-5, p 1e-4, never met in these runs")
    with open(toml_path, "rb") as f:
        flow = tomllib.load(f)["flow"]
    result = {"case": "cylinder Re 100 on overset grids, dt 0.05, one process each; carena stops "
                      "its outer iterations where the momentum residual has fallen by %g from "
                      "the residual of the last step's fields (at most %d)" %
                      (flow["outer_tolerance"], flow["max_outer"]),
              "machine": {"logical_cpus": os.cpu_count(), "kernel": platform.release()},
              "openfoam_setup": "overPimpleDyMFoam v1912, dynamicOversetFvMesh, inverseDistance, "
                                "backward, linearUpwind, PIMPLE at most %d outer x 2 correctors "
                                "(residual control: %s), relaxation U 0.9 p 0.5, "
                                "p PBiCGStab+DILU" % (outer, control),
              "cases": {}}
    histories = {}
    for i in range(0, len(args), 4):
        kind, carena_wall, of_wall, t0 = args[i], float(args[i + 1]), float(args[i + 2]), float(args[i + 3])
        cdir, odir = os.path.join(out, "carena-" + kind), os.path.join(out, "openfoam-" + kind)
        s = json.load(open(os.path.join(cdir, "summary.json")))["results"]
        ct, cx, cy = carena_forces(os.path.join(cdir, "forces.csv"))
        ot, ocd, ocl = read_coefficients(os.path.join(odir, "postProcessing", "forceCoeffs", "0",
                                                      "coefficient.dat"))
        histories[kind] = (ct, cx, cy, ot, ocd, ocl)
        log = os.path.join(odir, "log.overPimpleDyMFoam")
        carena = {"wall_s": carena_wall, "steps": s["steps"]["value"],
                  "mean_outer_iterations": s["mean_outer_iterations"]["value"],
                  "overset_receptors": s.get("overset_receptors", {}).get("value"),
                  "overset_holes": s.get("overset_holes", {}).get("value")}
        openfoam = {"wall_s": of_wall, "steps": count(log, "Time ="),
                    "outer_iterations": count(log, "PIMPLE: iteration"),
                    "steps_converged": count(log, "PIMPLE: converged in")}
        if kind == "fixed":
            try:
                carena["figures"] = shedding(ct, cx, cy, t0, "carena forces.csv")
                openfoam["figures"] = shedding(ot, ocd, ocl, t0, "OpenFOAM coefficient.dat")
            except SystemExit as e:  # a smoke run too short to shed
                carena["figures"] = openfoam["figures"] = {}
                result["cases"].setdefault(kind, {})["error"] = str(e)
        else:
            carena["figures"] = {"mean_cd_after_%g" % t0: mean_after(ct, cx, t0)}
            openfoam["figures"] = {"mean_cd_after_%g" % t0: mean_after(ot, ocd, t0)}
        with open(log) as f:
            text = f.read()
        at = text.rfind("Overset analysis")
        if at >= 0:
            openfoam["overset_analysis_last_step"] = " ".join(text[at:at + 400].split()[:24])
        figures = {k: carena["figures"][k] / openfoam["figures"][k] - 1.0
                   for k in carena["figures"] if k != "cycles"}
        result["cases"].setdefault(kind, {}).update({
            "carena": carena, "openfoam": openfoam,
            "carena_over_openfoam_minus_one": figures,
            "openfoam_wall_over_carena_wall": of_wall / carena_wall,
            "per_outer_iteration_openfoam_over_carena":
                (of_wall / max(1, openfoam["outer_iterations"])) /
                (carena_wall / max(1.0, carena["steps"] * carena["mean_outer_iterations"]))})
    json.dump(result, open(os.path.join(out, "overset-cylinder.json"), "w"), indent=1)
    print(json.dumps(result, indent=1))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(len(histories), 1, figsize=(8, 3.2 * len(histories)), squeeze=False)
    for ax, (kind, (ct, cx, cy, ot, ocd, ocl)) in zip(axes[:, 0], histories.items()):
        ax.plot(ct, cx, label="carena Cd", lw=1.0)
        ax.plot(ot, ocd, "--", label="OpenFOAM Cd", lw=1.0)
        if kind == "fixed":
            ax.plot(ct, cy, label="carena Cl", lw=0.8)
            ax.plot(ot, ocl, "--", label="OpenFOAM Cl", lw=0.8)
            ax.set_ylim(-1.0, 2.0)
        else:
            ax.set_ylim(0.0, 3.0)
        ax.set_title("cylinder Re 100, overset, %s" % kind)
        ax.set_xlabel("t U / D")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    png = os.path.join(out, "overset-cylinder.png")
    if os.path.exists(png):  # an earlier plot is kept under its date, as the JSON
        import datetime
        stamp = datetime.datetime.fromtimestamp(os.path.getmtime(png)).strftime("%Y%m%dT%H%M%S")
        os.replace(png, os.path.join(out, "overset-cylinder.%s.png" % stamp))
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
