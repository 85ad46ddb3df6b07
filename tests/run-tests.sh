#!/bin/sh
# Set up a fresh Debian 12 machine, build everything and run the whole test suite. The editor's
# rendering tests need real OpenGL: ctest runs under Xvfb with Mesa's software rasteriser, and
# NSS_REQUIRE_GL makes a missing GL context a failure instead of a skip.
set -eu
cd "$(dirname "$0")/.."
sh packaging/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
export NSS_REQUIRE_GL=1 LIBGL_ALWAYS_SOFTWARE=1
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --test-dir build --output-on-failure -j2
