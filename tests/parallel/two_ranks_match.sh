#!/bin/bash
# The lid-driven cavity (Re 100, 33 x 33, t = 2) run by `carena run` on one block in one
# process and on 4 blocks over 2 MPI ranks (issue 3): the centrelines must agree to 1e-8 of the
# lid velocity. Tight linear-solver tolerances, so that what is compared is the discretization
# and the parallel exchange, not two solver stopping points.
# Then the 2-rank run stopped at t = 1 (checkpoints of each rank's blocks) and resumed with
# --resume to t = 2 must reproduce the uninterrupted 2-rank run bit for bit (the fields) and to
# the last digit written (centrelines, residuals).
# Then the grid cut into 3 blocks (flow.grid.split) on 2 ranks: 3 blocks do not balance over 2
# ranks, so the job cuts them further, interfaces and all; the centrelines must again agree to
# 1e-8 with the one-block run, and the load balance be within 1.1.
# usage: two_ranks_match.sh CARENA MPIEXEC CASE_FILE OUTPUT_FOLDER
set -euo pipefail
carena=$1 mpiexec=$2 case_file=$3 out=$4
mkdir -p "$(dirname "$out")"  # (the logs beside it: a first test run alone finds no folder)
common=(--overwrite --set flow.t_end=2 --set "flow.grid.points=[33, 33, 2]"
  --set flow.momentum_solver.rtol=1e-12 --set flow.pressure_solver.rtol=1e-12
  --set flow.pressure_solver.rtol_intermediate=0)
"$carena" run "$case_file" -o "$out/one" "${common[@]}" > "$out.one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/two" "${common[@]}" \
  --set "flow.grid.split=[2, 2, 1]" > "$out.two.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/resumed" "${common[@]}" \
  --set "flow.grid.split=[2, 2, 1]" --set flow.checkpoint.interval=10 --set flow.t_end=1 \
  > "$out.resumed.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/resumed" "${common[@]}" \
  --set "flow.grid.split=[2, 2, 1]" --set flow.checkpoint.interval=10 --resume \
  >> "$out.resumed.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/three" "${common[@]}" \
  --set "flow.grid.split=[3, 1, 1]" > "$out.three.log" 2>&1
grep "blocks cut for 2 ranks" "$out.three.log"
cmp "$out/two/centrelines.csv" "$out/resumed/centrelines.csv"
cmp <(tail -n 1 "$out/two/residuals.csv") <(tail -n 1 "$out/resumed/residuals.csv")
# the final fields (float64 in the VTK files) bit for bit: the uninterrupted run writes them
# as its first output, the resumed one as its second
for f in "$out"/two/fields_000000/*.vts; do
  cmp "$f" "$out/resumed/fields_000001/$(basename "$f")"
done
echo "resumed on 2 ranks: the uninterrupted run's centrelines, last residuals and final fields"
python3 - "$out/one" "$out/two" "$out/three" <<'PY'
import csv, json, sys
one, two, three = sys.argv[1], sys.argv[2], sys.argv[3]
def centrelines(folder):
    with open(f"{folder}/centrelines.csv") as f:
        rows = list(csv.reader(f))[1:]
    return [[float(v) for v in r] for r in rows]
def value(folder, key):
    return json.load(open(f"{folder}/summary.json"))["results"][key]["value"]
a, b = centrelines(one), centrelines(two)
assert len(a) == len(b), f"{len(a)} and {len(b)} centreline rows"
diff = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
print(f"1 block on 1 rank against 4 blocks on 2 ranks: centreline difference {diff:.3e}")
assert value(two, "ranks") == 2 and value(two, "blocks") == 4, "not 4 blocks over 2 ranks"
assert value(one, "steps") == value(two, "steps"), "different step counts"
assert value(one, "points") == value(two, "points"), "different point counts"
assert diff <= 1e-8, f"difference {diff:.3e} above 1e-8"
c = centrelines(three)
assert len(a) == len(c), f"{len(a)} and {len(c)} centreline rows"
diff = max(abs(x - y) for ra, rc in zip(a, c) for x, y in zip(ra, rc))
blocks, balance = value(three, "blocks"), value(three, "load_imbalance")
print(f"1 block on 1 rank against 3 blocks cut into {blocks:.0f} on 2 ranks (load imbalance "
      f"{balance:.3f}): centreline difference {diff:.3e}")
assert value(three, "ranks") == 2 and blocks > 3, "the 3 blocks were not cut for 2 ranks"
assert balance <= 1.1, f"load imbalance {balance:.3f} above 1.1"
assert value(one, "points") == value(three, "points"), "different point counts"
assert diff <= 1e-8, f"difference {diff:.3e} above 1e-8"
print("match")
PY
