#!/bin/sh
# Set up a fresh Debian 12 machine, build everything and run the whole test suite.
set -eu
cd "$(dirname "$0")/.."
sh packaging/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
ctest --test-dir build --output-on-failure -j2
