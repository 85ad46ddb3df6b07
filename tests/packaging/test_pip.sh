#!/bin/sh
# The Python module installs anywhere with pip, offline, with only the build tools Debian ships: from a copy
# of the source (a user's checkout: no build folders), `pip install .` into a venv that sees Debian's NumPy
# (--system-site-packages), then a wheel built from it (`pip wheel`, reusing the first build) installed into
# a fresh venv; the whole pytest suite runs against the installed module, from outside the source tree. In a
# plain venv without NumPy the wheel installs (--no-deps) and imports, and asking for an array says NumPy is
# missing; with NumPy in it, pip check passes and a fit, samples and a solve work. Nothing is downloaded
# (PIP_NO_INDEX).
# Usage: test_pip.sh SOURCE_DIR BUILD_DIR (the build's executable is what the suite compares with)
set -eu
SRC=$1
BUILD=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_CACHE_DIR=1
unset PYTHONPATH

mkdir "$T/src"
tar -C "$SRC" --exclude='./build*' --exclude=./.git -cf - . | tar -C "$T/src" -xf -
/usr/bin/python3 -m venv --system-site-packages "$T/venv"
(cd "$T/src" && "$T/venv/bin/pip" install --no-build-isolation . >"$T/install.log" 2>&1) ||
    { tail -40 "$T/install.log"; fail "pip install . (offline, --no-build-isolation) into a venv"; }
v=$(sed -n 's/^project(NullspaceStudio VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")
"$T/venv/bin/pip" show nullspace-studio >"$T/show.txt" 2>&1 || { cat "$T/show.txt"; fail "pip show"; }
grep -qx "Version: $v" "$T/show.txt" || fail "pip does not list nullspace-studio $v: $(cat "$T/show.txt")"

run_suite() {  # venv what
    (cd "$T" && NSS_DEMOS="$SRC/resources/demos" NSS_ROBOTS="$SRC/robots" NSS_EXE="$BUILD/app/nullspace-studio" \
        NSS_CACHE_DIR="$T/cache" "$1/bin/python" -m pytest -q -p no:cacheprovider "$SRC/tests/python" >"$T/pytest.log" 2>&1) ||
        { tail -30 "$T/pytest.log"; fail "the test suite against the module in $2"; }
    "$1/bin/python" -c "import nullspace_studio as n; assert n.__file__.startswith('$1/'), n.__file__" ||
        fail "the suite did not use the module in $2"
    echo "$2: $(tail -1 "$T/pytest.log")"
}
run_suite "$T/venv" "a venv by pip install ."

(cd "$T/src" && "$T/venv/bin/pip" wheel --no-build-isolation --no-deps -w "$T/dist" . >"$T/wheel.log" 2>&1) ||
    { tail -40 "$T/wheel.log"; fail "pip wheel"; }
wheel=$(ls "$T"/dist/nullspace_studio-"$v"-cp3*-linux_x86_64.whl) || fail "no wheel: $(ls "$T/dist")"
/usr/bin/python3 -m zipfile -l "$wheel" >"$T/wheel.txt"
grep -q "nullspace_studio/__init__.py" "$T/wheel.txt" && grep -q "nullspace_studio/_core" "$T/wheel.txt" ||
    fail "the wheel lacks the module: $(cat "$T/wheel.txt")"
mkdir "$T/unzipped" && /usr/bin/python3 -m zipfile -e "$wheel" "$T/unzipped"
if ldd "$T"/unzipped/nullspace_studio/_core*.so | grep -E "libnullspace-studio|not found"; then
    fail "the wheel's module needs a library it does not bring"
fi
/usr/bin/python3 -m venv --system-site-packages "$T/fresh"
"$T/fresh/bin/pip" install "$wheel" >"$T/fresh.log" 2>&1 || { cat "$T/fresh.log"; fail "installing the wheel"; }
run_suite "$T/fresh" "a fresh venv from the wheel"

/usr/bin/python3 -m venv "$T/plain"
"$T/plain/bin/pip" install --no-deps "$wheel" >"$T/plain.log" 2>&1 || { cat "$T/plain.log"; fail "the wheel into a plain venv"; }
(cd "$T" && "$T/plain/bin/python" - "$SRC/resources/demos/grasp.csv" <<'PY') || fail "the module in a plain venv without NumPy"
import sys
import nullspace_studio as n
take = n.read_take(sys.argv[1])
assert set(take.bodies) == {"Cup", "Hand"}, take.bodies
try:
    take.body("Cup")
    print("NumPy arrays without NumPy?", file=sys.stderr)
    sys.exit(1)
except ImportError as e:
    assert "numpy" in str(e).lower(), e
PY
# NumPy present in the plain venv (Debian's, copied in as a user's own install would be): pip sees it
# as the requirement met, and the module works with arrays.
site=$("$T/plain/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
cp -r /usr/lib/python3/dist-packages/numpy /usr/lib/python3/dist-packages/numpy-*info "$site/"
"$T/plain/bin/pip" check >"$T/check.log" 2>&1 || { cat "$T/check.log"; fail "pip check in the plain venv with NumPy"; }
(cd "$T" && "$T/plain/bin/python" - "$SRC/resources/demos/grasp.csv" "$SRC/robots/ur5/ur5.urdf" <<'PY') || fail "the module in a plain venv with NumPy"
import sys
import nullspace_studio as n
skill = n.fit(sys.argv[1], fixed="Cup", constrained="Hand")
assert skill.model == "cylindrical", skill.model
poses = skill.sample(50, seed=3)
assert poses.shape == (50, 7) and abs(skill.distance(poses)).max() < 1e-6
solved = n.solve(skill, sys.argv[2], "base_link", "tool0", [0.3, 0, 0.15, 0.7071068, 0, 0, 0.7071068], count=3, seed=1)
assert len(solved) >= 1, solved
PY
echo "pip OK: $(basename "$wheel")"
