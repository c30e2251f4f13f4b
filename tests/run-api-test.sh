#!/usr/bin/env bash
# Runs one C or C++ API test for ctest: `run-api-test.sh COMMAND...` (the test program and its
# scratch directory, possibly behind valgrind). Passes when the command exits 0 and its
# standard output says "all checks passed" (what tests/c/check.h and tests/cpp/check.h print
# when every check held); shows the whole output either way.
set -uo pipefail
out="$("$@")"
status=$?
printf '%s\n' "$out"
[ "$status" -eq 0 ] || { echo "FAILED: $1 exited with $status" >&2; exit 1; }
grep -q "all checks passed" <<<"$out" || { echo "FAILED: $1 did not print 'all checks passed'" >&2; exit 1; }
