#!/bin/sh
# The whole suite again with AddressSanitizer + UndefinedBehaviorSanitizer on our code (core, solver,
# editor and their tests), under Xvfb like run-tests.sh. Expects run-tests.sh's packages installed.
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNSS_SANITIZE=ON -DNSS_BUILD_BENCHMARKS=OFF -DNSS_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan
# Leaks inside system libraries (assimp, Qt's platform plugins...) are not ours: suppressed by library.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export NSS_REQUIRE_GL=1 LIBGL_ALWAYS_SOFTWARE=1
# The variation studies (48 and 24 variations) take 75 s and 50 s in Release, ten times that here: four each check the memory.
export NSS_VARIATIONS=4
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --test-dir build-asan --output-on-failure -j2 \
    -E "package_installs_and_runs|headless_build_links_no_gui|test_gui_"
# The editor's widget and document tests need no GL: without a display, so that Qt's offscreen platform
# does not load GLX and Mesa, whose JIT allocations LeakSanitizer cannot attribute (see below).
env -u DISPLAY ctest --test-dir build-asan --output-on-failure -j2 -R "test_gui_document|test_gui_handles|test_gui_monkey"
# The rendering tests: every ASan and UBSan check, but no leak report: Mesa's llvmpipe allocates from
# JIT code that LeakSanitizer cannot unwind through (and so cannot attribute or suppress).
ASAN_OPTIONS="detect_leaks=0:strict_string_checks=1" \
    xvfb-run -a -s "-screen 0 1600x1000x24" ctest --test-dir build-asan --output-on-failure -R test_gui_render
