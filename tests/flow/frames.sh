#!/bin/bash
# Frames of the body hierarchy carrying grid blocks ([[flow.frame]], docs/overset.md "Frames on
# bodies"), each against the same motion reached another way:
#  1. a frame on the inertial frame turning the cylinder O-grid about (0.5, 0, 0) at 0.5 rad/s
#     (cases/frame_orbit.toml) against [flow.motion]'s prescribed rotation about that point:
#     forces.csv bit for bit (the same poses, the same lagged assemblies);
#  2. twin cylinders moved by the flow as one body, the lower O-grid on a frame of the body that
#     does not turn (cases/frame_twin_body.toml), against the body carrying both O-grids
#     itself: bodies.csv (motion and loads) to 1e-3 of each column's largest value. The poses
#     are composed in another order, and round-off can flip an overset donor choice that is a
#     tie: on one process the two runs agree in every digit written, on 2 ranks they part at
#     the tenth digit on step 4 and by 1.9e-4 after 30 steps. A wrong composition (the parent's
#     rotation left out of the frame's velocity) is 2.9 off;
#  3. the same twin with the frame turning at 0.5 rad/s: the moment of [flow.forces] (its centre
#     moves with the body the frame hangs on) equals the body's fluid moment in bodies.csv.
# usage: frames.sh CARENA CASES_FOLDER OUTPUT_FOLDER
set -euo pipefail
carena=$1 cases=$2 out=$3
mkdir -p "$out"
"$carena" run "$cases/frame_orbit.toml" -o "$out/orbit" --overwrite > "$out/orbit.log" 2>&1
"$carena" run "$cases/restart_overset_towed.toml" -o "$out/orbit_prescribed" --overwrite \
  --set flow.t_end=0.3 --set "flow.motion.velocity=[0, 0, 0]" \
  --set "flow.motion.angular_velocity=[0, 0, 0.5]" --set "flow.motion.centre=[0.5, 0, 0]" \
  > "$out/orbit_prescribed.log" 2>&1
cmp "$out/orbit/forces.csv" "$out/orbit_prescribed/forces.csv"
echo "a frame on the inertial frame: the prescribed rotation's forces, bit for bit"
"$carena" run "$cases/frame_twin_body.toml" -o "$out/twin" --overwrite > "$out/twin.log" 2>&1
# the same body carrying both O-grids: the frame's section removed, its block added to the body's
sed -e '/^\[\[flow.frame\]\]/,/^point = /d' \
  -e 's/^blocks = \["upper"\]/blocks = ["upper", "lower"]/' "$cases/frame_twin_body.toml" \
  > "$out/twin_direct.toml"
if grep -q "^\[\[flow.frame\]\]" "$out/twin_direct.toml"; then echo "the frame was not removed"; exit 1; fi
"$carena" run "$out/twin_direct.toml" -o "$out/twin_direct" --overwrite > "$out/twin_direct.log" 2>&1
python3 - "$out/twin/bodies.csv" "$out/twin_direct/bodies.csv" <<'PY'
import csv, sys
def rows(f):
    with open(f) as h:
        r = list(csv.reader(h))
    return r[0], [[float(v) for v in x] for x in r[1:]]
head, a = rows(sys.argv[1])
_, b = rows(sys.argv[2])
assert len(a) == len(b) == 30, f"{len(a)} and {len(b)} rows"
worst = 0.0
for c in range(2, len(head)):
    scale = max(abs(r[c]) for r in a)
    if scale > 0.0:
        worst = max(worst, max(abs(x[c] - y[c]) for x, y in zip(a, b)) / scale)
yaw = max(abs(r[7]) for r in a)
assert yaw > 0.05, f"the body hardly turned ({yaw} rad): the test would not see the frame's pose"
print(f"a frame on a body: the body's motion and loads as carrying both grids, to {worst:.2e}")
assert worst <= 1e-3, "the frame moves its grid otherwise than the body would"
PY
sed -e 's/^point = \[0.0, -1.5, 0.0\].*/&\nrate = 0.5/' "$cases/frame_twin_body.toml" > "$out/twin_turning.toml"
grep -q "^rate = 0.5" "$out/twin_turning.toml"
"$carena" run "$out/twin_turning.toml" -o "$out/twin_turning" --overwrite > "$out/twin_turning.log" 2>&1
python3 - "$out/twin_turning/forces.csv" "$out/twin_turning/bodies.csv" <<'PY'
import csv, sys
def rows(f):
    with open(f) as h:
        return [[float(v) for v in x] for x in list(csv.reader(h))[1:]]
forces, bodies = rows(sys.argv[1]), rows(sys.argv[2])
assert len(forces) == len(bodies) == 30
# forces.csv: step, t, pressure F (3), M (3), viscous F (3), M (3); bodies.csv: step, t, eta,
# nu, fluid F (3), M (3)
mz = [f[7] + f[13] for f in forces]
scale = max(abs(b[19]) for b in bodies)
worst = max(abs(m - b[19]) for m, b in zip(mz, bodies)) / scale
print(f"a turning frame on the body: [flow.forces] Mz as the body's, to {worst:.2e}")
assert worst <= 1e-8, "the moment centre of the frame's walls is not the body's"
print("frames match")
PY
