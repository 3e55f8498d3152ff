#!/bin/bash
# The SST flat plate (cases/flatplate_sst.toml on its 35 x 25 level, t = 0.5) run by
# `carena run` in one process and over 2 MPI ranks (the block cut in two along the plate): the
# skin friction along the plate and the drag must agree to 1e-8 of themselves. Tight tolerances
# for every linear system, so that what is compared is the discretization and the parallel
# exchange (the wall distance over the ranks, k and omega's halos, the gathered fields).
# With a fifth argument "as-is" the case's grid is taken as it is (the overset plate, whose
# components' levels --set cannot reach; there the job also cuts the blocks for the ranks and
# turbulence meets the overset coupling across them).
# usage: two_ranks_sst.sh CARENA MPIEXEC CASE_FILE OUTPUT_FOLDER [as-is]
set -euo pipefail
carena=$1 mpiexec=$2 case_file=$3 out=$4
mkdir -p "$(dirname "$out")"  # (the logs beside it: a first test run alone finds no folder)
grid=(--set grid.plate.level=3)
if [ "${5:-}" = as-is ]; then grid=(); fi
common=(--overwrite "${grid[@]}" --set flow.t_end=0.5 --set flow.steady_tolerance=0
  --set flow.momentum_solver.rtol=1e-13 --set flow.pressure_solver.rtol=1e-13
  --set flow.pressure_solver.rtol_intermediate=0 --set flow.turbulence_solver.rtol=1e-13)
"$carena" run "$case_file" -o "$out/one" "${common[@]}" > "$out.one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/two" "${common[@]}" \
  > "$out.two.log" 2>&1
python3 - "$out/one" "$out/two" <<'PY'
import csv, json, os, sys
one, two = sys.argv[1], sys.argv[2]
def cf(folder):
    with open(f"{folder}/wall_distribution.csv") as f:
        rows = list(csv.reader(f))[1:]
    return {round(float(r[0]), 12): float(r[4]) for r in rows}
def value(folder, key):
    return json.load(open(f"{folder}/summary.json"))["results"][key]["value"]
a, b = cf(one), cf(two)
assert set(a) == set(b), "the two runs sample different wall points"
worst = max(abs(a[x] - b[x]) / max(abs(a[x]), 1e-30) for x in a if abs(a[x]) > 1e-6)
cd1, cd2 = value(one, "last_Cx"), value(two, "last_Cx")
print(f"1 rank against 2: Cf differs by {worst:.3e} of itself at most, Cd by {abs(cd1 - cd2) / cd1:.3e}")
assert value(two, "ranks") == 2, "not on 2 ranks"
assert value(one, "steps") == value(two, "steps"), "different step counts"
assert worst <= 1e-8 and abs(cd1 - cd2) <= 1e-8 * cd1, "the ranks change the answer"
for f in ("one", "two"):
    assert os.path.exists(os.path.join(os.path.dirname(one), f, "fields.pvd")), "no VTK output"
print("match")
PY
