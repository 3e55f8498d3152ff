#!/bin/bash
# The towed overset cylinder (tests/flow/cases/restart_overset_towed.toml: an O-grid moving
# through a Cartesian background, t = 0.3, 30 steps) run by `carena run` in one process and
# over 2 MPI ranks (issue 7: blocks on different ranks donate to each other). On 2 ranks the job
# cuts the background for balance and assembles on the uncut grid, so the forces on the
# cylinder must agree with one process's to 1e-8 of their largest value at every step, with the
# same overset counts. Tight tolerances for every linear system, so that what is compared is the
# coupling across ranks, not two solver stopping points. Then a 2-rank run stopped at t = 0.15
# (checkpoints of each rank's blocks) and resumed with --resume to t = 0.3 must reproduce the
# uninterrupted 2-rank run's forces to the last digit written. And 1 rank against 2 with SST,
# and with a body moved by the flow (its motion and loads in bodies.csv to 1e-8).
# usage: two_ranks_overset.sh CARENA MPIEXEC CASE_FILE OUTPUT_FOLDER
set -euo pipefail
carena=$1 mpiexec=$2 case_file=$3 out=$4
mkdir -p "$(dirname "$out")"  # (the logs beside it: a first test run alone finds no folder)
common=(--overwrite --set flow.t_end=0.3 --set flow.max_outer=6 --set flow.outer_tolerance=1e-10
  --set flow.momentum_solver.rtol=1e-13 --set flow.pressure_solver.rtol=1e-13
  --set flow.pressure_solver.rtol_intermediate=0)
"$carena" run "$case_file" -o "$out/one" "${common[@]}" > "$out.one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/two" "${common[@]}" \
  > "$out.two.log" 2>&1
grep -q "overset blocks cut for 2 ranks" "$out.two.log"
# the same with SST (k and omega carried onto every new connectivity, the wall distance to the
# moved body recomputed each step), t = 0.1
sst=(--set flow.t_end=0.1 --set flow.turbulence.model=sst --set flow.nu=1e-4
  --set "flow.turbulence.freestream_velocity=[1.0, 0.0, 0.0]" --set flow.turbulence_solver.rtol=1e-13)
"$carena" run "$case_file" -o "$out/sst_one" "${common[@]}" "${sst[@]}" > "$out.sst_one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/sst_two" "${common[@]}" \
  "${sst[@]}" > "$out.sst_two.log" 2>&1
# a body moved by the flow (restart_overset_body.toml beside the case: free in surge, sway and
# yaw): every rank integrates the same body state from the loads summed over the ranks
body_case="$(dirname "$case_file")/restart_overset_body.toml"
"$carena" run "$body_case" -o "$out/body_one" "${common[@]}" > "$out.body_one.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$body_case" -o "$out/body_two" "${common[@]}" \
  > "$out.body_two.log" 2>&1
# the resumed run with the case's own tolerances (as the one-process restart test: with the
# tight ones above, quantities at round-off level, the side force of this symmetric flow,
# differ in their last digits after a restart on one process too)
own=(--overwrite --set flow.t_end=0.3)
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/whole" "${own[@]}" \
  > "$out.whole.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/resumed" "${own[@]}" \
  --set flow.t_end=0.15 > "$out.resumed.log" 2>&1
"$mpiexec" -np 2 --oversubscribe "$carena" run "$case_file" -o "$out/resumed" "${own[@]}" \
  --resume >> "$out.resumed.log" 2>&1
cmp "$out/whole/forces.csv" "$out/resumed/forces.csv"
cmp <(tail -n 1 "$out/whole/residuals.csv") <(tail -n 1 "$out/resumed/residuals.csv")
echo "resumed on 2 ranks: the uninterrupted run's forces and last residuals"
python3 - "$out/one" "$out/two" <<'PY'
import csv, json, sys
one, two = sys.argv[1], sys.argv[2]
def forces(folder):
    with open(f"{folder}/forces.csv") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]
def value(folder, key):
    return json.load(open(f"{folder}/summary.json"))["results"][key]["value"]
def difference(one, two, rows):
    head, a = forces(one)
    _, b = forces(two)
    assert len(a) == len(b) and len(a) >= rows, f"{len(a)} and {len(b)} force rows"
    # each column against the largest value of its unit ([N], [N m], [-]): the side force and
    # the moments about x and z are round-off by symmetry here, so the drag is their scale
    unit = [h[h.find("["):] for h in head]
    worst = 0.0
    for c in range(2, len(head)):
        scale = max(abs(r[k]) for r in a for k in range(2, len(head)) if unit[k] == unit[c])
        worst = max(worst, max(abs(x[c] - y[c]) for x, y in zip(a, b)) / scale)
    return worst
worst = difference(one, two, 30)
print(f"1 rank against 2: forces differ by {worst:.3e} of their largest value at most")
worst_sst = difference(one + "/../sst_one", two + "/../sst_two", 10)
print(f"the same with SST: {worst_sst:.3e}")
assert worst_sst <= 1e-8, "the ranks change the SST answer"
def table(file):
    with open(file) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:]]
head, a = table(one + "/../body_one/bodies.csv")
_, b = table(two + "/../body_two/bodies.csv")
assert len(a) == len(b) == 30, f"{len(a)} and {len(b)} body rows"
worst_body = 0.0
for c in range(2, len(head)):  # each column against its own largest value
    scale = max(abs(r[c]) for r in a)
    if scale > 0.0:
        worst_body = max(worst_body, max(abs(x[c] - y[c]) for x, y in zip(a, b)) / scale)
print(f"a body moved by the flow: its motion and loads differ by {worst_body:.3e} at most")
assert worst_body <= 1e-8, "the ranks change the body's motion"
assert value(two, "ranks") == 2, "not on 2 ranks"
for key in ("steps", "overset_receptors", "overset_holes", "overset_orphans",
            "overset_uncovered_points"):
    assert value(one, key) == value(two, key), f"{key}: {value(one, key)} and {value(two, key)}"
i1, i2 = value(one, "fringe_imbalance_max"), value(two, "fringe_imbalance_max")
assert abs(i1 - i2) <= 1e-6 * i1, f"fringe imbalance {i1} and {i2}"
assert worst <= 1e-8, "the ranks change the answer"
print("match")
PY
