#!/bin/bash
# Frames of the body hierarchy carrying grid blocks ([[flow.frame]], docs/overset.md "Frames on
# bodies"), each against the same motion reached another way:
#  1. a frame on the inertial frame turning the cylinder O-grid about (0.5, 0, 0) at 0.5 rad/s
#     (cases/frame_orbit.toml) against [flow.motion]'s prescribed rotation about that point:
#     forces.csv bit for bit (the same poses, the same lagged assemblies);
#  2. twin cylinders moved by the flow as one body, the lower O-grid on a frame of the body that
#     does not turn (cases/frame_twin_body.toml), against the body carrying both O-grids
#     itself: bodies.csv (motion and loads) to 1e-9 of each column's largest value (the poses
#     are composed in another order, so round-off may differ).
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
! grep -q "flow.frame" "$out/twin_direct.toml"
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
assert worst <= 1e-9, "the frame moves its grid otherwise than the body would"
print("frames match")
PY
