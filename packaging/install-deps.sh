#!/bin/sh
# Installs the Debian 12 packages Nullspace Studio builds and tests with (only those missing).
set -eu
PKGS="build-essential cmake ninja-build pkg-config libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev libassimp-dev liburdfdom-dev libfcl-dev libnlopt-cxx-dev libtinyxml2-dev qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev libopenscenegraph-dev qttranslations5-l10n fonts-wqy-microhei xvfb xauth libgl1-mesa-dri desktop-file-utils appstream dpkg-dev file clang-14 libclang-rt-14-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml liborocos-kdl-dev lintian python3-venv python3-pip python3-setuptools python3-wheel"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "installing:$missing"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
