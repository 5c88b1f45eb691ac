# testlib.sh — helpers for lasr's shell tests (source it).
# check DESC CMD...   runs CMD, counts pass/fail;  finish prints "N passed, N failed".
LASR_BIN=${LASR_BIN:-lasr}
T=${LASR_TEST_TMP:-/tmp/lasr-test-sh}
SRC=${LASR_SOURCE_DIR:-.}
rm -rf "$T" && mkdir -p "$T"
PASSED=0; FAILED=0
check() {
    local desc=$1; shift
    if "$@"; then PASSED=$((PASSED+1)); else FAILED=$((FAILED+1)); echo "FAIL: $desc" >&2; fi
}
finish() {
    echo "$PASSED passed, $FAILED failed"
    [ "$FAILED" -eq 0 ] && [ "$PASSED" -gt 0 ]
}
