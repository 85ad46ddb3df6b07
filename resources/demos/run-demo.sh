#!/bin/sh
# Set up, build, and fit every bundled demonstration take; prints the nullspace and the constraints
# each skill came out as.
set -eu
cd "$(dirname "$0")/../.."
sh packaging/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target nullspace-studio
NSS=build/app/nullspace-studio
D=resources/demos
OUT=build/demo-skills
OBJ=resources/objects/objects.json
mkdir -p "$OUT"
fit() {  # skill fixed constrained
    skill=$1; fixed=$2; constrained=$3
    printf '%-6s ' "$skill"
    "$NSS" fit "$D/$skill.csv" --fixed "$fixed" --constrained "$constrained" --objects "$OBJ" -o "$OUT/$skill.skill.json"
}
fit grasp Cup Hand
fit place Table Bottle
fit move Table Cup
fit pull Table Hand/pinch_point
fit mix Cup Spoon/tip
fit pour Cup Bottle
"$NSS" sample "$OUT/grasp.skill.json" --count 5 --seed 1
"$NSS" mesh-fit resources/objects/cup.stl --name cup >/dev/null
echo "skills written to $OUT/"
# With a display, open the editor on the demo project (the grasp with its objects and fitted skill).
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "opening the editor on resources/demos/grasp.nssproj"
    "$NSS" resources/demos/grasp.nssproj
fi
