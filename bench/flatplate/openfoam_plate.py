#!/usr/bin/python3
"""Writes the OpenFOAM v1912 simpleFoam kOmegaSST case of the NASA TMR flat plate that
bench/flatplate/run compares carena with, on carena's own grid: the points of the formatted
Plot3D file that `carena run cases/flatplate_sst.toml --set case.job=grid` writes become the
mesh's vertices (137 x 97 points are the TMR's 136 x 96 cells, CFL3D's cell-centred layout),
written directly as a polyMesh. Boundaries as carena's: velocity inlet, outflow at p = 0, a far
field on top (freestream velocity and pressure), a symmetry plane ahead of the plate, the plate
resolved to the wall (k = 0, omega from the first cell, nu_t = 0). Free stream from the same
intensity and viscosity ratio; k and omega advected at first order as carena's; momentum
linearUpwind (second order).

usage: openfoam_plate.py GRID.xyz CASE_DIR --nu NU --k K --omega W [--iterations N]
"""
import argparse
import os


def header(cls, obj, note=""):
    n = ' note "%s";' % note if note else ""
    return "FoamFile { version 2.0; format ascii; class %s;%s object %s; }\n\n" % (cls, n, obj)


def read_plot3d(path):
    tokens = open(path).read().split()
    if int(tokens[0]) != 1:
        raise SystemExit("openfoam_plate.py: %s: one block expected" % path)
    ni, nj, nk = (int(t) for t in tokens[1:4])
    n = ni * nj * nk
    vals = [float(t) for t in tokens[4:4 + 3 * n]]
    return ni, nj, nk, vals[:n], vals[n:2 * n], vals[2 * n:3 * n]


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def mesh(case, ni, nj, x, y, zs):
    pts = []
    for z in zs:
        for j in range(nj):
            for i in range(ni):
                pts.append((x[i + ni * j], y[i + ni * j], z))

    def p(i, j, k):
        return i + ni * (j + nj * k)

    ci = ni - 1

    def cell(i, j):
        return i + ci * j

    faces, owner, neigh = [], [], []
    for j in range(nj - 1):
        for i in range(ni - 1):
            if i + 1 < ni - 1:  # +x neighbour
                faces.append((p(i + 1, j, 0), p(i + 1, j + 1, 0), p(i + 1, j + 1, 1), p(i + 1, j, 1)))
                owner.append(cell(i, j))
                neigh.append(cell(i + 1, j))
            if j + 1 < nj - 1:  # +y neighbour
                faces.append((p(i, j + 1, 0), p(i, j + 1, 1), p(i + 1, j + 1, 1), p(i + 1, j + 1, 0)))
                owner.append(cell(i, j))
                neigh.append(cell(i, j + 1))
    n_internal = len(faces)
    # the leading edge: the point of the bottom row at x = 0
    i_le = min(range(ni), key=lambda i: abs(x[i]))
    patches = []

    def patch(name, kind, items):
        patches.append((name, kind, len(faces), len(items)))
        for f, c in items:
            faces.append(f)
            owner.append(c)

    patch("inflow", "patch", [((p(0, j, 0), p(0, j, 1), p(0, j + 1, 1), p(0, j + 1, 0)), cell(0, j))
                              for j in range(nj - 1)])
    patch("outflow", "patch", [((p(ni - 1, j, 0), p(ni - 1, j + 1, 0), p(ni - 1, j + 1, 1),
                                 p(ni - 1, j, 1)), cell(ni - 2, j)) for j in range(nj - 1)])
    bottom = lambda i: ((p(i, 0, 0), p(i + 1, 0, 0), p(i + 1, 0, 1), p(i, 0, 1)), cell(i, 0))
    patch("symmetry", "symmetryPlane", [bottom(i) for i in range(i_le)])
    patch("plate", "wall", [bottom(i) for i in range(i_le, ni - 1)])
    patch("top", "patch", [((p(i, nj - 1, 0), p(i, nj - 1, 1), p(i + 1, nj - 1, 1),
                             p(i + 1, nj - 1, 0)), cell(i, nj - 2)) for i in range(ni - 1)])
    sides = []
    for j in range(nj - 1):
        for i in range(ni - 1):
            sides.append(((p(i, j, 0), p(i, j + 1, 0), p(i + 1, j + 1, 0), p(i + 1, j, 0)), cell(i, j)))
            sides.append(((p(i, j, 1), p(i + 1, j, 1), p(i + 1, j + 1, 1), p(i, j + 1, 1)), cell(i, j)))
    patch("frontAndBack", "empty", sides)
    n_cells = (ni - 1) * (nj - 1)
    note = "nPoints:%d nCells:%d nFaces:%d nInternalFaces:%d" % (len(pts), n_cells, len(faces),
                                                                n_internal)
    d = case + "/constant/polyMesh/"
    write(d + "points", header("vectorField", "points") + "%d\n(\n" % len(pts) +
          "".join("(%.17g %.17g %.17g)\n" % q for q in pts) + ")\n")
    write(d + "faces", header("faceList", "faces") + "%d\n(\n" % len(faces) +
          "".join("4(%d %d %d %d)\n" % f for f in faces) + ")\n")
    write(d + "owner", header("labelList", "owner", note) + "%d\n(\n" % len(owner) +
          "".join("%d\n" % o for o in owner) + ")\n")
    write(d + "neighbour", header("labelList", "neighbour", note) + "%d\n(\n" % len(neigh) +
          "".join("%d\n" % o for o in neigh) + ")\n")
    b = header("polyBoundaryMesh", "boundary") + "%d\n(\n" % len(patches)
    for name, kind, start, n in patches:
        extra = " inGroups 1(wall);" if kind == "wall" else ""
        b += "    %s { type %s;%s nFaces %d; startFace %d; }\n" % (name, kind, extra, n, start)
    write(d + "boundary", b + ")\n")
    # the plate's face centres along x, in the patch's face order, for the Cf analysis
    write(case + "/plate_faces.txt", "".join("%.17g\n" % (0.5 * (x[i] + x[i + 1]))
                                             for i in range(i_le, ni - 1)))
    return n_cells


def fields(case, nu, k, w):
    def field(cls, name, dims, internal, bcs):
        body = header(cls, name) + "dimensions %s;\ninternalField uniform %s;\nboundaryField\n{\n" % (
            dims, internal)
        for patch, bc in bcs.items():
            body += "    %s { %s }\n" % (patch, bc)
        write(case + "/0/" + name, body + "}\n")

    sym, empty = "type symmetryPlane;", "type empty;"
    field("volVectorField", "U", "[0 1 -1 0 0 0 0]", "(1 0 0)", {
        "inflow": "type fixedValue; value uniform (1 0 0);",
        "outflow": "type zeroGradient;",
        "top": "type freestreamVelocity; freestreamValue uniform (1 0 0); value uniform (1 0 0);",
        "symmetry": sym, "plate": "type noSlip;", "frontAndBack": empty})
    field("volScalarField", "p", "[0 2 -2 0 0 0 0]", "0", {
        "inflow": "type zeroGradient;", "outflow": "type fixedValue; value uniform 0;",
        "top": "type freestreamPressure; freestreamValue uniform 0; value uniform 0;",
        "symmetry": sym, "plate": "type zeroGradient;", "frontAndBack": empty})
    for name, dims, value, wall in (
            ("k", "[0 2 -2 0 0 0 0]", k, "type fixedValue; value uniform 0;"),
            ("omega", "[0 0 -1 0 0 0 0]", w, "type omegaWallFunction; value uniform %g;" % w)):
        field("volScalarField", name, dims, "%g" % value, {
            "inflow": "type fixedValue; value uniform %g;" % value,
            "outflow": "type inletOutlet; inletValue uniform %g; value uniform %g;" % (value, value),
            "top": "type inletOutlet; inletValue uniform %g; value uniform %g;" % (value, value),
            "symmetry": sym, "plate": wall, "frontAndBack": empty})
    field("volScalarField", "nut", "[0 2 -1 0 0 0 0]", "0", {
        "inflow": "type calculated; value uniform 0;", "outflow": "type calculated; value uniform 0;",
        "top": "type calculated; value uniform 0;", "symmetry": sym,
        "plate": "type nutLowReWallFunction; value uniform 0;", "frontAndBack": empty})
    write(case + "/constant/transportProperties", header("dictionary", "transportProperties") +
          "transportModel Newtonian;\nnu %.10g;\n" % nu)
    write(case + "/constant/turbulenceProperties", header("dictionary", "turbulenceProperties") +
          "simulationType RAS;\nRAS { RASModel kOmegaSST; turbulence on; printCoeffs on; }\n")


def system(case, iterations, span):
    write(case + "/system/controlDict", header("dictionary", "controlDict") + """\
application simpleFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime %d;
deltaT 1;
writeControl runTime;
writeInterval %d;
purgeWrite 1;
writeFormat ascii;
writePrecision 12;
runTimeModifiable false;
functions
{
    wallShearStress { type wallShearStress; libs ("libfieldFunctionObjects.so");
                      patches (plate); writeControl writeTime; log false; }
    forceCoeffs { type forceCoeffs; libs ("libforces.so"); writeControl timeStep;
                  writeInterval 10; patches (plate); rho rhoInf; rhoInf 1; log false;
                  CofR (0 0 0); liftDir (0 1 0); dragDir (1 0 0); pitchAxis (0 0 1);
                  magUInf 1; lRef 1; Aref %.10g; }
}
""" % (iterations, iterations, 2.0 * span))
    write(case + "/system/fvSchemes", header("dictionary", "fvSchemes") + """\
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) bounded Gauss linearUpwind grad(U);
    div(phi,k) bounded Gauss upwind;
    div(phi,omega) bounded Gauss upwind;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
wallDist { method meshWave; }
""")
    write(case + "/system/fvSolution", header("dictionary", "fvSolution") + """\
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-10; relTol 0.05; }
    "(U|k|omega)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0.1; }
}
SIMPLE
{
    consistent yes;
    nNonOrthogonalCorrectors 0;
    residualControl { p 1e-7; U 1e-8; "(k|omega)" 1e-8; }
}
relaxationFactors { equations { U 0.9; k 0.7; omega 0.7; } }
""")


def main():
    a = argparse.ArgumentParser()
    a.add_argument("grid")
    a.add_argument("case")
    a.add_argument("--nu", type=float, required=True)
    a.add_argument("--k", type=float, required=True)
    a.add_argument("--omega", type=float, required=True)
    a.add_argument("--iterations", type=int, default=20000)
    o = a.parse_args()
    ni, nj, nk, x, y, z = read_plot3d(o.grid)
    if nk != 2:
        raise SystemExit("openfoam_plate.py: a one-cell-thick grid (nk = 2) expected")
    span = z[ni * nj] - z[0]
    n = mesh(o.case, ni, nj, x[:ni * nj], y[:ni * nj], (z[0], z[ni * nj]))
    fields(o.case, o.nu, o.k, o.omega)
    system(o.case, o.iterations, span)
    print("openfoam_plate.py: %d cells in %s" % (n, o.case))


if __name__ == "__main__":
    main()
