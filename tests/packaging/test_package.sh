#!/bin/sh
# The installed program works: cmake --install to a fresh prefix and the .deb (cpack, dependencies
# from dpkg-shlibdeps) unpacked into a clean tree both run --version and a fit on their own demo
# data and play the tea task on both robots; the desktop entry and the AppStream metainfo validate.
# Usage: test_package.sh SOURCE_DIR BUILD_DIR
set -eu
SRC=$1
BUILD=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

run_installed() {  # root-of-tree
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
    [ -f "$1/share/man/man1/nullspace-studio.1" ] || fail "man page missing"
    [ -f "$1/share/applications/org.nullspacestudio.NullspaceStudio.desktop" ] || fail "desktop entry missing"
    [ -f "$1/share/metainfo/org.nullspacestudio.NullspaceStudio.metainfo.xml" ] || fail "metainfo missing"
    [ -f "$1/share/icons/hicolor/scalable/apps/org.nullspacestudio.NullspaceStudio.svg" ] || fail "icon missing"
    [ -f "$1/share/mime/packages/nullspace-studio.xml" ] || fail "MIME type missing"
}

# 1. cmake --install to an arbitrary prefix.
cmake --install "$BUILD" --prefix "$T/prefix" >/dev/null
run_installed "$T/prefix"

# 2. The .deb, unpacked into a clean tree.
(cd "$BUILD" && cpack -G DEB -B "$T/cpack" >/dev/null) || fail "cpack"
deb=$(ls "$T"/cpack/*.deb)
dpkg-deb -f "$deb" Depends | grep -q "libqt5widgets5" || fail "Depends from dpkg-shlibdeps lacks Qt: $(dpkg-deb -f "$deb" Depends)"
dpkg-deb -f "$deb" Depends | grep -q "libopenscenegraph" || fail "Depends lacks OpenSceneGraph"
dpkg-deb -x "$deb" "$T/deb"
run_installed "$T/deb/usr"

# 3. Desktop integration files validate.
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$SRC/packaging/org.nullspacestudio.NullspaceStudio.desktop" || fail "desktop entry"
fi
if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net "$SRC/packaging/org.nullspacestudio.NullspaceStudio.metainfo.xml" >/dev/null || fail "metainfo"
fi
echo "package OK: $(basename "$deb")"
