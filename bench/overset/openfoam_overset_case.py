#!/usr/bin/python3
"""Writes the OpenFOAM v1912 overPimpleDyMFoam case that bench/overset/cylinder compares carena
with, set up as the package's tutorial incompressible/overPimpleDyMFoam/cylinder does it (a body
mesh merged into a background mesh, zoneID 0 / 1 from topoSet and setFields, an `overset` patch
on the body mesh's outer face, inverseDistance interpolation, dynamicOversetFvMesh), but on the
grids of carena's cases:

  fixed  cases/overset_cylinder_re100.toml: the O-grid (128 x 60 cells, first cell 0.01, to
         r = 4) in a 120 x 120 background of 60 x 60 clustered to 0.1 at the centre; a stream of
         1 m/s; t = 0..END.
  towed  bench/overset/cylinder_towed.toml: the same O-grid towed at 1 m/s in -x through fluid
         at rest, in a background uniform along the path (400 cells over x = -25..15, h = 0.1)
         and clustered in y as above; impulsive start.

Laminar, nu = 0.01 (Re = 100); backward (BDF2) time stepping and linearUpwind convection as
carena; PIMPLE with carena's max_outer outer correctors and under-relaxation (as
bench/cylinder/run needed for pimpleFoam at this step); forceCoeffs on the cylinder every 2
steps. The overset pressure matrix is not symmetric: p takes PBiCGStab with DILU (as the
tutorial; GAMG does not take overset matrices in v1912).

usage: openfoam_overset_case.py CASE_DIR --kind fixed|towed --dt DT --end T [--np P]
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cylinder"))
from openfoam_case import (block_mesh, control_dict, fv_schemes, growth_ratio,  # noqa: E402
                           header, write, write_laminar_run)

SPAN = 0.1


def centre_grading(cells, half_length, first):
    """blockMesh multi-grading of a line of `cells` cells clustered to `first` at its middle
    (geometric, as carena's side = "centre"): two halves, each half the length and the cells."""
    half = cells // 2
    r = growth_ratio(half, first, half_length)
    e = r ** (half - 1)  # largest cell over the smallest
    return "((0.5 0.5 %.12g) (0.5 0.5 %.12g))" % (1.0 / e, e)


def background_extent(kind):
    """x0, x1, cells and grading in x of the background."""
    if kind == "fixed":
        return -30.0, 30.0, 120, centre_grading(120, 30.0, 0.1)
    return -25.0, 15.0, 400, "1"


def background_mesh(kind):
    x0, x1, nx, gx = background_extent(kind)
    y0, y1, ny, gy = -30.0, 30.0, 120, centre_grading(120, 30.0, 0.1)
    v = [(x0, y0, 0), (x1, y0, 0), (x1, y1, 0), (x0, y1, 0),
         (x0, y0, SPAN), (x1, y0, SPAN), (x1, y1, SPAN), (x0, y1, SPAN)]
    out = [header("dictionary", "blockMeshDict"), "scale 1;\n\nvertices\n(\n"]
    out += ["    (%.12g %.12g %.12g)\n" % p for p in v]
    out.append(");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (%d %d 1) simpleGrading (%s %s 1)\n);\n\n"
               % (nx, ny, gx, gy))
    out.append("edges\n(\n);\n\nboundary\n(\n")
    out.append("    farfield\n    {\n        type patch;\n        faces\n        (\n"
               "            (0 4 7 3)\n            (1 2 6 5)\n            (0 1 5 4)\n"
               "            (3 7 6 2)\n        );\n    }\n")
    out.append("    frontAndBack\n    {\n        type empty;\n        faces\n        (\n"
               "            (0 3 2 1)\n            (4 5 6 7)\n        );\n    }\n);\n")
    return "".join(out)


def residual_control(u_rel_tol):
    if u_rel_tol > 0.0:
        return "        U { tolerance 0; relTol %g; }" % u_rel_tol
    return "        U { tolerance 1e-5; relTol 0; }\n        p { tolerance 1e-4; relTol 0; }"


class OGrid:
    cells_around = 128
    cells_radial = 60
    first = 0.01
    outer = 4.0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--kind", choices=["fixed", "towed"], required=True)
    p.add_argument("--dt", type=float, default=0.05)
    p.add_argument("--end", type=float, default=150.0)
    p.add_argument("--outer-correctors", type=int, default=6)
    p.add_argument("--correctors", type=int, default=2)
    p.add_argument("--relax-u", type=float, default=0.9)
    p.add_argument("--relax-p", type=float, default=0.5)
    p.add_argument("--np", type=int, default=1)
    # > 0: stop the PIMPLE loop when U's initial residual has fallen by this factor from the
    # step's first outer iteration (then one final iteration), comparable to carena's
    # outer_tolerance but not the same (bench/overset/cylinder); 0: absolute controls (U 1e-5,
    # p 1e-4), which these runs never meet
    p.add_argument("--u-rel-tol", type=float, default=0.0)
    a = p.parse_args()
    c = a.case
    body = c + "/cylinderMesh"
    write(body + "/system/blockMeshDict", block_mesh(OGrid, "oversetPatch", "overset"))
    stream = (1.0, 0.0, 0.0) if a.kind == "fixed" else (0.0, 0.0, 0.0)
    body_velocity = (0.0, 0.0, 0.0) if a.kind == "fixed" else (-1.0, 0.0, 0.0)
    control = control_dict("overPimpleDyMFoam", a.end, a.dt,
                           libs='libs ("liboverset.so" "libfvMotionSolvers.so");\n')
    # blockMesh of the body mesh reads its own system/controlDict
    write(body + "/system/controlDict", control)
    write(c + "/system/controlDict", control)
    write(c + "/system/blockMeshDict", background_mesh(a.kind))
    # a point in the background's corner, far from the body: the background's region, and the
    # pressure reference
    corner = "(%g -29.9 0.05)" % (background_extent(a.kind)[0] + 0.1)
    write(c + "/system/topoSetDict", header("dictionary", "topoSetDict") + """\
actions
(
    { name c0; type cellSet; action new; source regionToCell; insidePoints (%s); }
    { name c1; type cellSet; action new; source cellToCell; set c0; }
    { name c1; type cellSet; action invert; }
    { name movingZone; type cellZoneSet; action new; source setToCellZone; set c1; }
);
""" % corner)
    write(c + "/system/setFieldsDict", header("dictionary", "setFieldsDict") + """\
defaultFieldValues ( volScalarFieldValue zoneID 123 );
regions
(
    cellToCell { set c0; fieldValues ( volScalarFieldValue zoneID 0 ); }
    cellToCell { set c1; fieldValues ( volScalarFieldValue zoneID 1 ); }
);
""")
    write(c + "/constant/dynamicMeshDict", header("dictionary", "dynamicMeshDict") + """\
dynamicFvMesh dynamicOversetFvMesh;
solver multiSolidBodyMotionSolver;
multiSolidBodyMotionSolverCoeffs
{
    movingZone
    {
        solidBodyMotionFunction linearMotion;
        linearMotionCoeffs { velocity (%g %g %g); }
    }
}
""" % body_velocity)
    write(c + "/system/fvSchemes", fv_schemes("""\
oversetInterpolation { method inverseDistance; }
fluxRequired { default no; pcorr; p; }
"""))
    write(c + "/system/fvSolution", header("dictionary", "fvSolution") + """\
solvers
{
    p { solver PBiCGStab; preconditioner DILU; tolerance 1e-6; relTol 0.01; }
    pFinal { $p; relTol 0; }
    pcorr { $pFinal; }
    pcorrFinal { $pFinal; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
}
PIMPLE
{
    momentumPredictor yes;
    correctPhi no;
    oversetAdjustPhi true;
    nOuterCorrectors %d;
    nCorrectors %d;
    nNonOrthogonalCorrectors 0;
    ddtCorr true;
    pRefPoint %s;
    pRefValue 0;
    residualControl
    {
%s
    }
}
relaxationFactors { fields { p %g; pFinal 1; } equations { U %g; UFinal 1; } }
""" % (a.outer_correctors, a.correctors, corner, residual_control(a.u_rel_tol), a.relax_p,
       a.relax_u))
    write_laminar_run(c, a.np)
    su = "(%g %g %g)" % stream
    if a.kind == "fixed":
        u_far = "type freestreamVelocity; freestreamValue uniform %s; value uniform %s;" % (su, su)
        p_far = "type freestreamPressure; freestreamValue uniform 0; value uniform 0;"
    else:
        # fluid at rest: freestreamVelocity divides by |U_inf|; the same switch on the flux
        # direction as carena's far field (velocity imposed where it enters, pressure where it
        # leaves) from inletOutlet and outletInlet
        u_far = "type inletOutlet; inletValue uniform %s; value uniform %s;" % (su, su)
        p_far = "type outletInlet; outletValue uniform 0; value uniform 0;"
    write(c + "/0/U", header("volVectorField", "U") + """\
dimensions [0 1 -1 0 0 0 0];
internalField uniform %s;
boundaryField
{
    cylinder { type movingWallVelocity; value uniform (0 0 0); }
    oversetPatch { type overset; }
    farfield { %s }
    frontAndBack { type empty; }
}
""" % (su, u_far))
    write(c + "/0/p", header("volScalarField", "p") + """\
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    cylinder { type zeroGradient; }
    oversetPatch { type overset; }
    farfield { %s }
    frontAndBack { type empty; }
}
""" % p_far)
    write(c + "/0/pointDisplacement", header("pointVectorField", "pointDisplacement") + """\
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    oversetPatch { patchType overset; type zeroGradient; }
    frontAndBack { type empty; }
    ".*" { type uniformFixedValue; uniformValue (0 0 0); }
}
""")
    write(c + "/0/zoneID", header("volScalarField", "zoneID") + """\
dimensions [0 0 0 0 0 0 0];
internalField uniform 0;
boundaryField
{
    oversetPatch { type overset; }
    frontAndBack { type empty; }
    ".*" { type zeroGradient; }
}
""")
    if a.kind == "fixed":
        # The start of shedding: a transverse velocity behind the cylinder, as bench/cylinder.
        write(c + "/system/setFieldsDict", header("dictionary", "setFieldsDict") + """\
defaultFieldValues ( volScalarFieldValue zoneID 123 volVectorFieldValue U (1 0 0) );
regions
(
    cellToCell { set c0; fieldValues ( volScalarFieldValue zoneID 0 ); }
    cellToCell { set c1; fieldValues ( volScalarFieldValue zoneID 1 ); }
    boxToCell { box (0.5 0 -1) (2.5 1 1); fieldValues ( volVectorFieldValue U (1 0.2 0) ); }
);
""")


if __name__ == "__main__":
    main()
