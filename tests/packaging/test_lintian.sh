#!/bin/sh
# Debian's policy checker on our packages: lintian finds no error and no warning (the tags it reports
# as information, such as a missing upstream signature, are printed but pass).
# Usage: test_lintian.sh PACKAGE.deb|PACKAGE.ddeb...
set -eu
[ $# -gt 0 ] || { echo "usage: test_lintian.sh PACKAGE..." >&2; exit 2; }
out=$(lintian --fail-on error,warning --tag-display-limit 0 "$@" 2>&1) && rc=0 || rc=$?
out=$(printf '%s\n' "$out" | grep -v "running with root privileges is not recommended" || true)
[ -n "$out" ] && printf '%s\n' "$out"
if [ "$rc" -ne 0 ]; then
    echo "FAIL: lintian (exit $rc) on $(for p in "$@"; do basename "$p"; done | tr '\n' ' ')" >&2
    exit 1
fi
echo "lintian: no errors or warnings in $# packages"
