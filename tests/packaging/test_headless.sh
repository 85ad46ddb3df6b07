#!/bin/sh
# A compute server's build: -DNSS_BUILD_EDITOR=OFF -DNSS_BUILD_PYTHON=OFF makes nullspace-studio with
# every headless command and no Qt or OpenSceneGraph library linked (ldd); render and the editor say
# they were not built; installed, a consumer project builds against it (find_package) and runs. Built with
# debug information (RelWithDebInfo), its packages are stripped and come with -dbgsym packages that hold
# the symbols, all passing lintian (when it is installed).
# Usage: test_headless.sh SOURCE_DIR
set -eu
SRC=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake -S "$SRC" -B "$T/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNSS_BUILD_EDITOR=OFF -DNSS_BUILD_PYTHON=OFF \
    -DBUILD_TESTING=OFF -DNSS_BUILD_BENCHMARKS=OFF >"$T/configure.log" 2>&1 || { cat "$T/configure.log"; fail "configure"; }
cmake --build "$T/build" >"$T/build.log" 2>&1 || { tail -30 "$T/build.log"; fail "build"; }
exe="$T/build/app/nullspace-studio"
[ -x "$exe" ] || fail "no executable at $exe"
if ldd "$exe" | grep -iE "libQt5|libosg|libOpenThreads|libGL"; then fail "the headless executable links a GUI library"; fi
ldd "$exe" | grep -q "libnullspace-studio-solver" || fail "the executable does not link the solver library"

"$exe" --version | grep -q "nullspace-studio" || fail "--version"
"$exe" fit "$SRC/resources/demos/grasp.csv" --fixed Cup --constrained Hand --objects "$SRC/resources/objects/objects.json" \
    -o "$T/grasp.skill.json" 2>"$T/fit.err" || { cat "$T/fit.err"; fail "fit"; }
grep -q cylindrical "$T/fit.err" || fail "fit did not find the grasp: $(cat "$T/fit.err")"
"$exe" sample "$T/grasp.skill.json" --count 5 --seed 1 -o "$T/poses.csv" || fail "sample"
[ "$(wc -l <"$T/poses.csv")" -ge 5 ] || fail "sample wrote $(wc -l <"$T/poses.csv") lines"
"$exe" sequence "$SRC/resources/tasks/tea/tea.ur5.json" -o "$T/plan.csv" 2>"$T/seq.err" || { cat "$T/seq.err"; fail "sequence"; }
set +e
"$exe" render "$T/grasp.skill.json" -o "$T/shot.png" 2>"$T/render.err"; rc=$?
set -e
[ "$rc" -eq 1 ] || fail "render exited $rc in a build without the editor"
grep -q "render was not built" "$T/render.err" || fail "render: $(cat "$T/render.err")"
[ ! -e "$T/shot.png" ] || fail "render wrote a file"
set +e
DISPLAY=:0 "$exe" "$T/grasp.skill.json" 2>"$T/editor.err"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "the editor was not built" "$T/editor.err" || fail "opening a file without the editor: $rc $(cat "$T/editor.err")"

cmake --install "$T/build" --prefix "$T/prefix" >/dev/null
"$T/prefix/bin/nullspace-studio" --version >/dev/null || fail "the installed headless program"
[ ! -e "$T/prefix/share/applications" ] || fail "a headless install has a desktop entry"
cmake -S "$SRC/tests/packaging/consumer" -B "$T/consumer" -DCMAKE_PREFIX_PATH="$T/prefix" >"$T/consumer.log" 2>&1 &&
    cmake --build "$T/consumer" >>"$T/consumer.log" 2>&1 || { cat "$T/consumer.log"; fail "consumer project"; }
"$T/consumer/consumer" "$T/grasp.skill.json" "$SRC/resources/demos/grasp.csv" "$SRC/robots/ur5/ur5.urdf" base tool0 |
    grep -q "^exported: URDF" || fail "consumer run"

# The packages of a build with debug information: stripped binaries, the symbols in -dbgsym packages.
(cd "$T/build" && cpack -G DEB -B "$T/cpack" >"$T/cpack.log" 2>&1) || { cat "$T/cpack.log"; fail "cpack"; }
for p in nullspace-studio libnullspace-studio-model0 libnullspace-studio-solver0; do
    deb=$(ls "$T/cpack/${p}_"*.deb) ddeb=$(ls "$T/cpack/${p}-dbgsym_"*.ddeb) || fail "no $p package with its -dbgsym: $(ls "$T/cpack")"
    dpkg-deb -x "$deb" "$T/deb-$p" && dpkg-deb -x "$ddeb" "$T/ddeb-$p"
    for f in $(find "$T/deb-$p/usr/bin" "$T/deb-$p/usr/lib" -type f -name "*nullspace-studio*" 2>/dev/null); do
        file "$f" | grep -q ", stripped" || fail "$f is not stripped"
        id=$(file "$f" | sed -n 's/.*BuildID\[sha1\]=\([0-9a-f]*\).*/\1/p')
        dbg=$T/ddeb-$p/usr/lib/debug/.build-id/$(echo "$id" | cut -c1-2)/$(echo "$id" | cut -c3-).debug
        [ -f "$dbg" ] || fail "$(basename "$f")'s symbols (build id $id) are not in $(basename "$ddeb")"
        readelf -S "$dbg" 2>/dev/null | grep -q "\.debug_info" || fail "$dbg holds no debug information"
    done
done
if command -v lintian >/dev/null; then
    sh "$SRC/tests/packaging/test_lintian.sh" "$T"/cpack/*.deb "$T"/cpack/*.ddeb || fail "lintian"
fi
echo "headless OK: $(ldd "$exe" | wc -l) libraries, none of Qt or OpenSceneGraph"
