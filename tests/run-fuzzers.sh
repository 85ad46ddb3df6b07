#!/bin/sh
# Builds the libFuzzer targets with clang (core only, ASan+UBSan) and runs each for a bounded number
# of inputs (about 20-30 s each on this machine) from a fixed seed, so a run is repeatable: what
# passes here passes in CI. The seed corpus is made from our fixtures; regressions under
# tests/fuzz/regressions/TARGET are replayed first. A finding leaves its input as build-fuzz/crash-*
# (or timeout-*): copy it into the regressions and fix it.
# Usage: sh tests/run-fuzzers.sh [SCALE: multiplies the number of inputs, default 1]
set -eu
cd "$(dirname "$0")/.."
SCALE=${1:-1}
# Leaks inside system libraries (urdfdom keeps a looping model alive through shared_ptr cycles) are
# not ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNSS_FUZZ=ON -DNSS_BUILD_PYTHON=OFF \
    -DNSS_BUILD_EDITOR=OFF -DNSS_BUILD_BENCHMARKS=OFF -DBUILD_TESTING=OFF >/dev/null
cmake --build build-fuzz
rm -f build-fuzz/crash-* build-fuzz/leak-* build-fuzz/timeout-* build-fuzz/oom-*
seeds() {  # target, then fixture globs
    t=$1; shift
    dir=build-fuzz/corpus/$t
    mkdir -p "$dir"
    for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/"; done
    echo "$dir"
}
run() {  # target corpus runs
    t=$1
    runs=$(( $3 * SCALE ))
    reg=tests/fuzz/regressions/$t
    if [ -d "$reg" ] && [ -n "$(ls "$reg")" ]; then
        ./build-fuzz/tests/fuzz/$t "$reg"/* >/dev/null 2>&1 || { echo "regression fails: $t"; ./build-fuzz/tests/fuzz/$t "$reg"/*; exit 1; }
    fi
    echo "fuzzing $t: $runs inputs"
    (cd build-fuzz && ./tests/fuzz/$t -seed=1 -runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "../$2" 2>&1 | grep -E "stat::number_of_executed_units|ERROR|SUMMARY|Test unit written" || true)
    for f in build-fuzz/crash-* build-fuzz/leak-* build-fuzz/timeout-* build-fuzz/oom-*; do
        if [ -e "$f" ]; then echo "FAIL: $t found an input that breaks it: $f"; exit 1; fi
    done
}
run fuzz_motive_csv "$(seeds fuzz_motive_csv tests/data/motive/*.csv)" 500
run fuzz_c3d "$(seeds fuzz_c3d tests/data/c3d/*.c3d)" 6000
run fuzz_skill_file "$(seeds fuzz_skill_file tests/data/skills/*.json resources/tasks/tea/skills/*.json)" 15000
run fuzz_object_library "$(seeds fuzz_object_library tests/data/objects/*.json resources/objects/objects.json)" 25000
run fuzz_project "$(seeds fuzz_project resources/demos/grasp.nssproj)" 15000
run fuzz_urdf "$(seeds fuzz_urdf tests/data/urdf/*.urdf robots/ur5/ur5.urdf)" 3000
# The bundled tasks with their paths made absolute (an input is read from /dev/shm), and the scenes.
tasks=$(seeds fuzz_task resources/tasks/tea/scene*.json)
for f in resources/tasks/tea/tea.*.json; do
    sed -e "s|\"\.\./\.\./\.\./robots/|\"$PWD/robots/|" -e "s|\"skills/|\"$PWD/resources/tasks/tea/skills/|" \
        -e "s|: \"scene|: \"$PWD/resources/tasks/tea/scene|" "$f" > "$tasks/$(basename "$f")"
done
run fuzz_task "$tasks" 4000
echo "fuzzers clean"
