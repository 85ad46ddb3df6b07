#!/bin/sh
# The house's floors: gui -> solver -> model, never an include back up; the core never needs the demo
# generator; public headers under nullspace_studio/ only (never Mozilla NSS's nss/). Usage: check_layers.sh SRC
set -u
SRC=${1:?usage: check_layers.sh SOURCE_DIR}
cd "$SRC" || exit 2
status=0
# forbid WHERE PATTERN WHY: every #include line under WHERE matching PATTERN is a failure.
forbid() {
    hits=$(grep -rnE --include='*.h' --include='*.cpp' "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)" $1 2>/dev/null)
    if [ -n "$hits" ]; then
        echo "$3:"
        echo "$hits" | sed 's/^/  /'
        status=1
    fi
}
solver_stages='nullspace_studio/(kinematics|collision|skills|export)/'
gui_headers='(document|panels|viewport|robot|undo|window)/|Q[A-Z]|osg|OpenThreads'
forbid "model" "$solver_stages" "model includes the solver"
forbid "model solver" "$gui_headers" "model or solver includes the editor, Qt or OpenSceneGraph"
forbid "model/include/nullspace_studio/io model/include/nullspace_studio/manifolds model/include/nullspace_studio/fitting \
        model/include/nullspace_studio/constraints model/include/nullspace_studio/*.h model/src/io model/src/manifolds \
        model/src/fitting model/src/constraints model/src/*.cpp solver python" \
       "nullspace_studio/synth/" "the core or solver includes the demo generator (synth/)"
forbid "model solver gui app python tests" "nss/" "a header included as nss/ (Mozilla NSS's folder)"
forbid "model/include solver/include" "urdf|fcl|assimp|nlopt|tinyxml2|(document|panels|viewport|robot|undo|window)/" \
       "a public header includes a private dependency"
# Every public header under nullspace_studio/, none left beside it.
stray=$(find model/include solver/include -name '*.h' ! -path '*/nullspace_studio/*')
if [ -n "$stray" ]; then echo "public headers outside include/nullspace_studio/: $stray"; status=1; fi
[ $status -eq 0 ] && echo "layers hold: model <- solver <- gui <- app; synth apart; headers under nullspace_studio/"
exit $status
