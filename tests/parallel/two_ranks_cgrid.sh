#!/bin/bash
# The NACA 0012 C-grid with SST (cases/naca0012_a0.toml on a coarser grid, 10 steps) run by
# `carena run` in one process and over 2 MPI ranks: the lone block is cut in two along i, and
# its wake cut, an interface of the block with itself, is cut with it (each piece joins the
# piece of the block that holds its image; grid::split_block). The force at every step and the
# pressure and skin friction at every wall point (the trailing edge, where the cut ends,
# included) must agree to 1e-8 of their scale. Tight tolerances for every linear system, so that
# what is compared is the discretization and the exchange across the ranks.
# usage: two_ranks_cgrid.sh CARENA MPIEXEC CASE_FILE OUTPUT_FOLDER
set -euo pipefail
carena=$1 mpiexec=$2 case_file=$3 out=$4
mkdir -p "$(dirname "$out")"  # (the logs beside it: a first test run alone finds no folder)
common=(--overwrite --set grid.foil.side_points=65 --set grid.foil.nj=49
  --set grid.foil.wake_points=25 --set grid.foil.first_spacing=4e-6 --set flow.t_end=0.1
  --set flow.forces.interval=1 --set flow.max_outer=4 --set flow.outer_tolerance=1e-10
  --set flow.momentum_solver.rtol=1e-13 --set flow.pressure_solver.rtol=1e-13
  --set flow.pressure_solver.rtol_intermediate=0 --set flow.turbulence_solver.rtol=1e-13)
"$carena" run "$case_file" -o "$out/one" "${common[@]}" > "$out.one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/two" "${common[@]}" \
  > "$out.two.log" 2>&1
python3 - "$out/one" "$out/two" <<'PY'
import csv, json, sys
one, two = sys.argv[1], sys.argv[2]
def rows(folder, name):
    with open(f"{folder}/{name}") as f:
        return [[float(v) for v in r] for r in list(csv.reader(f))[1:]]
def value(folder, key):
    return json.load(open(f"{folder}/summary.json"))["results"][key]["value"]
assert value(two, "ranks") == 2, "not on 2 ranks"
assert value(two, "blocks") == 2, "the block was not cut for the ranks"
fa, fb = rows(one, "forces.csv"), rows(two, "forces.csv")
assert len(fa) == len(fb) == 10, f"{len(fa)} and {len(fb)} force rows"
scale = max(abs(r[-3]) for r in fa)
force = max(abs(x - y) for ra, rb in zip(fa, fb) for x, y in zip(ra[-3:-1], rb[-3:-1])) / scale
wa, wb = rows(one, "wall_distribution.csv"), rows(two, "wall_distribution.csv")
assert len(wa) == len(wb) > 100, f"{len(wa)} and {len(wb)} wall samples"
cp_scale = max(abs(r[3]) for r in wa)
cf_scale = max(abs(r[4]) for r in wa)
cp = max(abs(a[3] - b[3]) for a, b in zip(wa, wb)) / cp_scale
cf = max(abs(a[4] - b[4]) for a, b in zip(wa, wb)) / cf_scale
xy = max(abs(a[c] - b[c]) for a, b in zip(wa, wb) for c in (0, 1))
print(f"1 rank against 2: force {force:.2e}, wall Cp {cp:.2e}, Cf {cf:.2e} of their scales")
assert xy < 1e-12, "the two runs sample different wall points"
assert force <= 1e-8 and cp <= 1e-8 and cf <= 1e-8, "the ranks change the answer"
print("match")
PY
