#!/bin/sh
# Regenerates the bundled demonstration takes with the project's own generator (seeded, reproducible).
# Usage: resources/demos/regenerate.sh [path/to/nullspace-studio]
set -eu
D=$(dirname "$0")
NSS=${1:-build/app/nullspace-studio}
for skill in grasp place move pull mix pour; do
    "$NSS" synth "$skill" --seed 2026 -o "$D/$skill.csv" --truth "$D/$skill.truth.json"
done
"$NSS" synth objects -o "$D/../objects"
"$NSS" synth tea --seed 2026 -o "$D/tea.csv" --truth "$D/tea.steps.json"
# The demo project the editor opens (README): the grasp take with the objects and its fitted skill.
"$NSS" fit "$D/grasp.csv" --fixed Cup --constrained Hand --objects "$D/../objects/objects.json" \
    --project "$D/grasp.nssproj" 2>/dev/null
# The tea-making task's skills (resources/tasks/tea), fitted from the bundled demonstrations.
T="$D/../tasks/tea/skills"
mkdir -p "$T"
for spec in "grasp Cup Hand" "pull Table Hand/pinch_point" "pour Cup Bottle" "place Table Bottle" \
            "mix Cup Spoon/tip" "move Table Cup"; do
    set -- $spec
    "$NSS" fit "$D/$1.csv" --fixed "$2" --constrained "$3" --objects "$D/../objects/objects.json" -o "$T/$1.skill.json" 2>/dev/null
done
