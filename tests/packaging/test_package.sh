#!/bin/sh
# The installed program works: cmake --install to a fresh prefix and the .deb packages (cpack
# components, dependencies from dpkg-shlibdeps) unpacked into a clean tree both run --version and a
# fit on their own demo data and play the tea task on both robots; a consumer project builds against
# each (find_package and pkg-config) and runs; the desktop entry and the AppStream metainfo validate.
# Usage: test_package.sh SOURCE_DIR BUILD_DIR
set -eu
SRC=$1
BUILD=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
listing() { dpkg-deb -c "$1" >"$T/listing"; cat "$T/listing"; }  # whole, so that grep -q stops no dpkg-deb

run_installed() {  # root-of-tree [matrix]
    exe="$1/bin/nullspace-studio"
    [ -x "$exe" ] || fail "$exe missing"
    env -u DISPLAY "$exe" --version | grep -q "nullspace-studio" || fail "$exe --version"
    share="$1/share/nullspace-studio"
    for f in robots/ur5/ur5.urdf robots/icub/icub_upper_body.urdf demos/grasp.csv demos/grasp.nssproj objects/objects.json objects/cup.stl; do
        [ -f "$share/$f" ] || fail "$share/$f not installed"
    done
    env -u DISPLAY "$exe" fit "$share/demos/grasp.csv" --fixed Cup --constrained Hand --objects "$share/objects/objects.json" \
        -o "$T/grasp.skill.json" 2>"$T/fit.err" || { cat "$T/fit.err"; fail "fit with the installed data"; }
    grep -q cylindrical "$T/fit.err" || fail "the installed fit did not find the grasp"
    for robot in ur5 icub; do
        env -u DISPLAY "$exe" sequence "$share/tasks/tea/tea.$robot.json" -o "$T/plan.csv" 2>"$T/seq.err" ||
            { cat "$T/seq.err"; fail "the installed tea task on the $robot"; }
        grep -q "solved 9 of 9 steps" "$T/seq.err" || fail "the installed tea task on the $robot: $(tail -1 "$T/seq.err")"
    done
    [ -f "$1/share/man/man1/nullspace-studio.1.gz" ] || fail "man page missing"
    [ -f "$1/share/applications/org.nullspacestudio.NullspaceStudio.desktop" ] || fail "desktop entry missing"
    [ -f "$1/share/metainfo/org.nullspacestudio.NullspaceStudio.metainfo.xml" ] || fail "metainfo missing"
    [ -f "$1/share/icons/hicolor/scalable/apps/org.nullspacestudio.NullspaceStudio.svg" ] || fail "icon missing"
    [ -f "$1/share/mime/packages/nullspace-studio.xml" ] || fail "MIME type missing"
    [ -f "$1/share/doc/nullspace-studio/copyright" ] || fail "copyright missing"
    consumer "$1" "${2:-}"
    # The Python module from the install (not the build tree), finding the libraries beside it.
    PYTHONPATH="$1/lib/python3/dist-packages" /usr/bin/python3 -c "
import nullspace_studio as n, sys
assert n.__file__.startswith('$1'), n.__file__
s = n.Skill.load('$T/grasp.skill.json')
assert s.model == 'cylindrical' and s.sample(4, seed=1).shape == (4, 7)
" || fail "the installed Python module"
}

# A lab's own project against the installed libraries, the whole public path (load, sample, fit, solve,
# export): with CMake's find_package built as the project builds (Release), with -march=native (where the
# CPU has AVX2: Eigen would align to 32-64 bytes there) and with -O0 -g, each under AddressSanitizer
# (whose Eigen frees through its own aligned allocator); then with pkg-config alone.
consumer_run() {  # binary root-of-tree what
    share="$2/share/nullspace-studio"
    ASAN_OPTIONS="detect_leaks=1" LSAN_OPTIONS="suppressions=$SRC/tests/lsan.supp:print_suppressions=0" \
        "$1" "$T/grasp.skill.json" "$share/demos/grasp.csv" "$share/robots/ur5/ur5.urdf" base tool0 >"$T/consumer.out" 2>&1 ||
        fail "consumer ($3) run: $(cat "$T/consumer.out")"
    grep -q "^cylindrical " "$T/consumer.out" && grep -q "6 joints" "$T/consumer.out" && grep -q "^fitted cylindrical" "$T/consumer.out" &&
        grep -qE "^solved [1-4] of 4" "$T/consumer.out" && grep -q "^exported: URDF 2 joints" "$T/consumer.out" ||
        fail "consumer ($3) output: $(cat "$T/consumer.out")"
}
consumer() {  # root-of-tree [matrix: the three ASan builds; else the Release one]
    hdr="$1/include/nullspace_studio"
    [ -f "$hdr/io/skill_file.h" ] && [ -f "$hdr/kinematics/kinematics.h" ] || fail "headers not installed in $hdr"
    [ ! -e "$1/include/nss" ] || fail "headers installed in include/nss (Mozilla NSS's folder)"
    [ ! -e "$hdr/synth" ] || fail "the demo generator's headers installed (it is not in the libraries)"
    if grep -rlE "#include <(urdf|fcl|assimp|nlopt|tinyxml2)" "$hdr"; then fail "a public header includes a private dependency"; fi
    for name in release debug native; do
        case "$name" in
            release) flags="-O3 -DNDEBUG" ;;
            debug) flags="-O0 -g" ;;
            native) grep -qw avx2 /proc/cpuinfo || continue; flags="-O2 -march=native" ;;
        esac
        [ "${2:-}" = matrix ] || [ "$name" = release ] || continue
        dir="$T/consumer-$name"
        rm -rf "$dir"
        cmake -S "$SRC/tests/packaging/consumer" -B "$dir" -DCMAKE_PREFIX_PATH="$1" -DCMAKE_BUILD_TYPE=None \
            "-DCMAKE_CXX_FLAGS=$flags -fsanitize=address -fno-omit-frame-pointer" >"$T/consumer.log" 2>&1 &&
            cmake --build "$dir" >>"$T/consumer.log" 2>&1 || { cat "$T/consumer.log"; fail "consumer project ($name: $flags) against $1"; }
        consumer_run "$dir/consumer" "$1" "$name: $flags, ASan"
        echo "consumer built with $flags -fsanitize=address: the whole public path ran clean"
    done
    pc=$(find "$1" -name nullspace-studio.pc)
    [ -n "$pc" ] || fail "no pkg-config file"
    flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs nullspace-studio) || fail "pkg-config"
    # shellcheck disable=SC2086
    c++ -O2 -o "$T/consumer-pc" "$SRC/tests/packaging/consumer/consumer.cpp" $flags -Wl,-rpath,"$(dirname "$(dirname "$pc")")" ||
        fail "consumer with pkg-config ($flags)"
    consumer_run "$T/consumer-pc" "$1" "pkg-config"
}

# 1. cmake --install to an arbitrary prefix.
cmake --install "$BUILD" --prefix "$T/prefix" >/dev/null
run_installed "$T/prefix" matrix

# 2. The .deb packages (the application, one per library, -dev, Python), unpacked into a clean tree.
(cd "$BUILD" && cpack -G DEB -B "$T/cpack" >/dev/null) || fail "cpack"
v=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$BUILD/CMakeCache.txt")
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
app="$T/cpack/nullspace-studio_${v}_amd64.deb" dev="$T/cpack/nullspace-studio-dev_${v}_amd64.deb"
model="$T/cpack/libnullspace-studio-model0_${v}_amd64.deb" solver="$T/cpack/libnullspace-studio-solver0_${v}_amd64.deb"
py="$T/cpack/python3-nullspace-studio_${v}_amd64.deb"
for d in "$app" "$model" "$solver" "$dev" "$py"; do [ -f "$d" ] || fail "cpack made no $(basename "$d"): $(ls "$T/cpack")"; done
dpkg-deb -f "$app" Depends | grep -q "libqt5widgets5" || fail "Depends from dpkg-shlibdeps lacks Qt: $(dpkg-deb -f "$app" Depends)"
dpkg-deb -f "$app" Depends | grep -q "libopenscenegraph" || fail "Depends lacks OpenSceneGraph"
for p in model solver; do
    dpkg-deb -f "$app" Depends | grep -q "libnullspace-studio-${p}0 (= $v)" || fail "the application does not depend on its $p library"
done
dpkg-deb -f "$model" Depends | grep -q "libassimp" || fail "the core library's Depends lack assimp: $(dpkg-deb -f "$model" Depends)"
dpkg-deb -f "$solver" Depends | grep -q "libfcl" || fail "the solver library's Depends lack FCL: $(dpkg-deb -f "$solver" Depends)"
dpkg-deb -f "$solver" Depends | grep -q "libnullspace-studio-model0 (= $v)" || fail "the solver library does not depend on the core"
for d in "$model" "$solver"; do
    if dpkg-deb -f "$d" Depends | grep -q "libqt5"; then fail "$(basename "$d") depends on Qt: $(dpkg-deb -f "$d" Depends)"; fi
    dpkg-deb -I "$d" triggers | grep -qx "activate-noawait ldconfig" || fail "$(basename "$d") has no ldconfig trigger"
done
listing "$model" | grep -q "usr/lib/$multiarch/libnullspace-studio-model.so.0" || fail "the core library is not in usr/lib/$multiarch"
listing "$solver" | grep -q "usr/lib/$multiarch/libnullspace-studio-solver.so.0" || fail "the solver library is not in usr/lib/$multiarch"
dpkg-deb -f "$dev" Depends | grep -q "libeigen3-dev" || fail "-dev lacks Eigen"
listing "$dev" | grep -q "NullspaceStudioConfig.cmake" || fail "-dev lacks the CMake package"
dpkg-deb -f "$py" Depends | grep -q "python3-numpy" || fail "the Python package does not depend on NumPy"
listing "$py" | grep -q "usr/lib/python3/dist-packages/nullspace_studio/_core" || fail "the Python package lacks the module"
for d in "$T"/cpack/*.deb; do
    for f in copyright changelog.gz; do
        listing "$d" | grep -q "usr/share/doc/$(dpkg-deb -f "$d" Package)/$f" || fail "$(basename "$d") has no $f"
    done
    dpkg-deb -x "$d" "$T/deb"
done
# Stripped (a build with debug information keeps it in -dbgsym packages: test_headless.sh checks those).
for f in "$T/deb/usr/bin/nullspace-studio" "$T/deb/usr/lib/$multiarch"/libnullspace-studio-*.so.0.*; do
    file "$f" | grep -q ", stripped" || fail "$f is not stripped: $(file "$f")"
done
[ -f "$T/deb/usr/share/man/man1/nullspace-studio.1.gz" ] || fail "the man page is not compressed"
gzip -t "$T/deb/usr/share/man/man1/nullspace-studio.1.gz" || fail "the man page is not gzip"
if command -v lintian >/dev/null; then
    sh "$SRC/tests/packaging/test_lintian.sh" "$T"/cpack/*.deb || fail "lintian"
else
    echo "lintian is not installed: the packages' policy check is skipped"
fi
run_installed "$T/deb/usr"

# 3. Desktop integration files validate.
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$SRC/packaging/org.nullspacestudio.NullspaceStudio.desktop" || fail "desktop entry"
fi
if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net "$SRC/packaging/org.nullspacestudio.NullspaceStudio.metainfo.xml" >/dev/null || fail "metainfo"
fi
echo "package OK: $(cd "$T/cpack" && ls *.deb | tr "\n" " ")"
