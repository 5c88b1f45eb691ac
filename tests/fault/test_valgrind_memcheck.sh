# test_valgrind_memcheck.sh — valgrind memcheck of small lasr runs (issue 8): no invalid
# read/write, no use of uninitialised values, no definite or indirect leak.
#   1. a tiny coupled run (the coupled_small scene over 20 days: mesh, CVODE, Newton,
#      result.h5, XDMF, summary) — exit code 0;
#   2. a chemistry-only run (sieve, CVODE, series.csv, summary) — exit code 0;
#   3. the I/O failure path (output folder below a regular file) — exit code 4;
#   4. the bad input path (unknown key) — exit code 2.
# valgrind's exit code for errors is 97 (--error-exitcode), distinct from lasr's 0/2/3/4,
# so "lasr's own exit code came back" proves memcheck found nothing.  "Possibly lost"
# and "still reachable" blocks are not errors here: they belong to libraries that keep
# process-lifetime caches (HDF5, OpenMPI), not to lasr's create/destroy pairs.
# Skipped (exit 77) without valgrind, and for a sanitizer build (LASR_SANITIZE): ASan's
# shadow memory and valgrind cannot run together.
source "$(dirname "$0")/../common/testlib.sh"

if ! command -v valgrind > /dev/null 2>&1; then
    echo "SKIP: valgrind not found (apt-get install valgrind)"; exit 77
fi
if [ -n "${ASAN_OPTIONS:-}" ] || ldd "$LASR_BIN" 2>/dev/null | grep -q 'libasan' \
   || grep -qa '__asan_init' "$LASR_BIN"; then
    echo "SKIP: $LASR_BIN is built with AddressSanitizer (LASR_SANITIZE=ON); valgrind needs a plain build"
    exit 77
fi

VG="valgrind -q --error-exitcode=97 --leak-check=full --show-leak-kinds=definite,indirect \
--errors-for-leak-kinds=definite,indirect --child-silent-after-fork=yes"
# (add --track-origins=yes by hand to find where an uninitialised value came from)

# The four runs go in parallel (each spends ~1.5 s of valgrind start-up on the shared
# libraries alone); each one's exit code lands in $T/NAME.rc.
# start NAME lasr-args...
start() {
    local name=$1; shift
    ( $VG "$LASR_BIN" "$@" > "$T/$name.out" 2> "$T/$name.log"; echo $? > "$T/$name.rc" ) &
}
# verdict NAME EXPECTED_RC
verdict() {
    local name=$1 want=$2 rc
    rc=$(cat "$T/$name.rc" 2>/dev/null || echo none)
    check "$name: exit code $want (got $rc; 97 = valgrind errors): $(grep -m5 '==[0-9]*==' "$T/$name.log")" \
        test "$rc" = "$want"
    check "$name: no valgrind report lines" test "$(grep -c '^==[0-9]*== [A-Z]' "$T/$name.log")" -eq 0
}

touch "$T/a_file"
printf 'physics:\n  mechanics: none\n  colour: red\n' > "$T/bad.yaml"
start coupled run "$SRC/tests/regress/data/coupled_small.yaml" -o "$T/coupled" --quiet --set time.end_days=20
start chem run "$SRC/scenarios/chem_ctp_38C.yaml" -o "$T/chem" --quiet --set time.end_days=14 \
    --set output.plot=false
start io_failure run "$SRC/scenarios/chem_ctp_38C.yaml" -o "$T/a_file/out" --quiet
start bad_input check "$T/bad.yaml"
wait

verdict coupled 0
check "coupled: summary status ok" grep -q '"status": "ok"' "$T/coupled/summary.json"
check "coupled: result.h5 written" test -s "$T/coupled/result.h5"
check "coupled: series.csv has the rows of t = 0 and 20" test "$(wc -l < "$T/coupled/series.csv")" -eq 3
verdict chem 0
check "chem: summary status ok" grep -q '"status": "ok"' "$T/chem/summary.json"
verdict io_failure 4
verdict bad_input 2

finish
