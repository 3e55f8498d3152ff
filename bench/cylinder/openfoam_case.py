#!/usr/bin/python3
"""Writes the OpenFOAM v1912 pimpleFoam case of the Re 100 cylinder that bench/cylinder/run
compares carena with: the same O-grid as cases/cylinder_re100.toml (cells around x cells
radial, geometric radial spacing from the given first cell to the outer radius, one cell
thick), nu = 0.01 (U = D = 1), BDF2 (backward), linearUpwind convection, PIMPLE with as many
outer correctors as carena's max_outer, free-stream far field (freestreamVelocity /
freestreamPressure: U_inf in, p = 0 out, as carena's far field) and forceCoeffs on the cylinder.

usage: openfoam_case.py CASE_DIR --cells-around N --cells-radial M --first F --outer R
                        --dt DT --end T --outer-correctors K --np P
"""
import argparse
import math
import os


def header(cls, obj):
    return ("FoamFile { version 2.0; format ascii; class %s; object %s; }\n\n" % (cls, obj))


def growth_ratio(n, first, length):
    """r with first (r^n - 1) / (r - 1) = length (bisection)."""
    lo, hi = 1.0 + 1e-12, 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if first * (mid ** n - 1.0) / (mid - 1.0) > length:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def block_mesh(a, outer_patch="farfield", outer_type="patch"):
    """The 4-block O-grid; its outer face is the patch `outer_patch` of type `outer_type`."""
    r0, r1, span = 0.5, a.outer, 0.1
    n_r = a.cells_radial
    ratio = growth_ratio(n_r, a.first, r1 - r0)
    expansion = ratio ** (n_r - 1)  # last cell over first
    quarter = a.cells_around // 4
    if quarter * 4 != a.cells_around:
        raise SystemExit("openfoam_case.py: --cells-around must be a multiple of 4")
    angles = [math.radians(45.0 + 90.0 * b) for b in range(4)]
    verts = []
    for z in (0.0, span):
        for th in angles:
            verts.append((r0 * math.cos(th), r0 * math.sin(th), z))
        for th in angles:
            verts.append((r1 * math.cos(th), r1 * math.sin(th), z))
    # index: inner b -> b, outer b -> 4 + b, plus 8 at z = span
    def v(kind, b, top):
        return (4 if kind == "outer" else 0) + (b % 4) + (8 if top else 0)
    out = [header("dictionary", "blockMeshDict"), "scale 1;\n\nvertices\n(\n"]
    out += ["    (%.12g %.12g %.12g)\n" % p for p in verts]
    out.append(");\n\nblocks\n(\n")
    for b in range(4):
        hexv = [v("inner", b, 0), v("outer", b, 0), v("outer", b + 1, 0), v("inner", b + 1, 0),
                v("inner", b, 1), v("outer", b, 1), v("outer", b + 1, 1), v("inner", b + 1, 1)]
        out.append("    hex (%s) (%d %d 1) simpleGrading (%.12g 1 1)\n"
                   % (" ".join(map(str, hexv)), n_r, quarter, expansion))
    out.append(");\n\nedges\n(\n")
    for b in range(4):
        mid = 0.5 * (angles[b] + angles[b] + math.pi / 2)
        for kind, r in (("inner", r0), ("outer", r1)):
            for top, z in ((0, 0.0), (1, span)):
                out.append("    arc %d %d (%.12g %.12g %.12g)\n"
                           % (v(kind, b, top), v(kind, b + 1, top), r * math.cos(mid),
                              r * math.sin(mid), z))
    out.append(");\n\nboundary\n(\n")
    def faces(kind):
        return "".join("            (%d %d %d %d)\n" % (v(kind, b, 0), v(kind, b + 1, 0),
                                                        v(kind, b + 1, 1), v(kind, b, 1))
                       for b in range(4))
    out.append("    cylinder\n    {\n        type wall;\n        faces\n        (\n%s        );\n    }\n"
               % faces("inner"))
    out.append("    %s\n    {\n        type %s;\n        faces\n        (\n%s        );\n    }\n"
               % (outer_patch, outer_type, faces("outer")))
    planes = ""
    for b in range(4):
        planes += "            (%d %d %d %d)\n" % (v("inner", b, 0), v("inner", b + 1, 0),
                                                   v("outer", b + 1, 0), v("outer", b, 0))
        planes += "            (%d %d %d %d)\n" % (v("inner", b, 1), v("outer", b, 1),
                                                   v("outer", b + 1, 1), v("inner", b + 1, 1))
    out.append("    frontAndBack\n    {\n        type empty;\n        faces\n        (\n%s        );\n    }\n"
               % planes)
    out.append(");\n")
    return "".join(out)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def control_dict(application, end, dt, libs=""):
    """controlDict: the run to `end` by `dt` (binary, only the last time kept) and forceCoeffs on
    the cylinder every 2 steps (U = D = 1, the one-cell span 0.1 as the reference area)."""
    return header("dictionary", "controlDict") + libs + """\
application %s;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime %g;
deltaT %g;
writeControl runTime;
writeInterval %g;
purgeWrite 1;
writeFormat binary;
writePrecision 10;
timeFormat general;
timePrecision 8;
runTimeModifiable false;
functions
{
    forceCoeffs
    {
        type forceCoeffs;
        libs ("libforces.so");
        writeControl timeStep;
        writeInterval 2;
        patches (cylinder);
        rho rhoInf;
        rhoInf 1;
        log false;
        CofR (0 0 0);
        liftDir (0 1 0);
        dragDir (1 0 0);
        pitchAxis (0 0 1);
        magUInf 1;
        lRef 1;
        Aref 0.1;
    }
}
""" % (application, end, dt, end)


def fv_schemes(extra=""):
    """fvSchemes: backward (BDF2), linearUpwind convection, linear gradients and Laplacians."""
    return header("dictionary", "fvSchemes") + """\
ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) Gauss linearUpwind grad(U);
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""" + extra


def write_laminar_run(case, processes):
    """decomposeParDict (simple, along x), Newtonian nu = 0.01 (Re 100 with U = D = 1), laminar."""
    write(case + "/system/decomposeParDict", header("dictionary", "decomposeParDict") + """\
numberOfSubdomains %d;
method simple;
coeffs { n (%d 1 1); }
""" % (processes, processes))
    write(case + "/constant/transportProperties", header("dictionary", "transportProperties") +
          "transportModel Newtonian;\nnu 0.01;\n")
    write(case + "/constant/turbulenceProperties", header("dictionary", "turbulenceProperties") +
          "simulationType laminar;\n")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--cells-around", type=int, default=128)
    p.add_argument("--cells-radial", type=int, default=96)
    p.add_argument("--first", type=float, default=0.01)
    p.add_argument("--outer", type=float, default=30.0)
    p.add_argument("--dt", type=float, default=0.05)
    p.add_argument("--end", type=float, default=150.0)
    p.add_argument("--outer-correctors", type=int, default=6)
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--correctors", type=int, default=2, help="pressure correctors per outer")
    p.add_argument("--relax-u", type=float, default=1.0)
    p.add_argument("--relax-p", type=float, default=1.0)
    a = p.parse_args()
    c = a.case
    write(c + "/system/blockMeshDict", block_mesh(a))
    write(c + "/system/controlDict", control_dict("pimpleFoam", a.end, a.dt))
    write(c + "/system/fvSchemes", fv_schemes())
    write(c + "/system/fvSolution", header("dictionary", "fvSolution") + """\
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-6; relTol 0.01; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes;
    nOuterCorrectors %d;
    nCorrectors %d;
    nNonOrthogonalCorrectors 0;
    pRefCell 0;
    pRefValue 0;
    residualControl
    {
        U { tolerance 1e-5; relTol 0; }
        p { tolerance 1e-4; relTol 0; }
    }
}
relaxationFactors { fields { p %g; pFinal 1; } equations { U %g; UFinal 1; } }
""" % (a.outer_correctors, a.correctors, a.relax_p, a.relax_u))
    write_laminar_run(c, a.np)
    # The start of shedding: a transverse velocity in a box behind the cylinder (setFields)
    # breaks the symmetry, as carena's weak Lamb-Oseen vortex does.
    write(c + "/system/setFieldsDict", header("dictionary", "setFieldsDict") + """\
defaultFieldValues ( volVectorFieldValue U (1 0 0) );
regions ( boxToCell { box (0.5 0 -1) (2.5 1 1); fieldValues ( volVectorFieldValue U (1 0.2 0) ); } );
""")
    write(c + "/0/U", header("volVectorField", "U") + """\
dimensions [0 1 -1 0 0 0 0];
internalField uniform (1 0 0);
boundaryField
{
    cylinder { type noSlip; }
    farfield { type freestreamVelocity; freestreamValue uniform (1 0 0); value uniform (1 0 0); }
    frontAndBack { type empty; }
}
""")
    write(c + "/0/p", header("volScalarField", "p") + """\
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    cylinder { type zeroGradient; }
    farfield { type freestreamPressure; freestreamValue uniform 0; value uniform 0; }
    frontAndBack { type empty; }
}
""")


if __name__ == "__main__":
    main()
