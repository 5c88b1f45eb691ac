# test_fuzz_scenario.sh — a bounded libFuzzer run of the scenario loader
# (tests/fuzz/fuzz_scenario.c: load + --set variants + validation + resolved round trip,
# under ASan and UBSan).  The test builds the target itself with clang in a build folder
# kept beside its scratch folder (incremental on later runs; LASR_FUZZ_BUILD overrides),
# then runs a fixed number of inputs from a fixed seed, so that a run is reproducible on
# one build: seeds are tests/fuzz/seeds/, scenarios/ and the hostile corpus
# tests/fault/corpus/ (replayed first: every past crash stays a regression case), with a
# dictionary of the schema's key names from `lasr describe`.  Any crash, leak, UB
# report, timeout or failed invariant stops libFuzzer with a non-zero status and writes
# an artifact.  Without clang + libFuzzer the test is skipped (exit 77), never passed.
source "$(dirname "$0")/../common/testlib.sh"
RUNS=${LASR_FUZZ_RUNS:-4000}

if ! command -v clang > /dev/null || ! command -v clang++ > /dev/null; then
    echo "skipped: clang not found (README: Hardening)"; exit 77
fi
echo 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { (void)d; return (int)(n & 0); }' > "$T/probe.c"
if ! clang -fsanitize=fuzzer "$T/probe.c" -o "$T/probe" 2> "$T/probe.err"; then
    echo "skipped: clang cannot link libFuzzer (install libclang-rt-14-dev): $(head -1 "$T/probe.err")"
    exit 77
fi

B=${LASR_FUZZ_BUILD:-${T%/}.build}
cmake -S "$SRC" -B "$B" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLASR_FUZZ=ON \
    > "$T/configure.log" 2>&1
check "fuzz build configures (log: $T/configure.log)" test $? -eq 0
cmake --build "$B" --target fuzz_scenario -j2 > "$T/build.log" 2>&1
check "fuzz_scenario builds (log: $T/build.log)" test $? -eq 0
FZ=$B/fuzz_scenario
[ -x "$FZ" ] || { finish; exit 1; }

# Dictionary: YAML punctuation plus every key and key segment of the schema.
{
    cat <<'DICT'
": "
"- "
"["
"]"
"{"
"}"
", "
"\""
"'"
"#"
"---"
"&a "
"*a"
"!!str "
"~"
"true"
"false"
".nan"
".inf"
"1e308"
"-0"
"\x0A  "
"\x0A- "
DICT
    "$LASR_BIN" describe 2> /dev/null | grep -oE '^  [a-z][a-z0-9_.]*' | tr -d ' ' | sort -u |
        while read -r k; do
            printf '"%s"\n' "$k"
            tr '.' '\n' <<< "$k"
        done | sed 's/^\([^"].*\)$/"\1"/' | sort -u
} > "$T/scenario.dict"
check "dictionary holds the schema keys" grep -q '"specimen.size_mm"' "$T/scenario.dict"

mkdir -p "$T/work" "$T/artifacts"
# Own settings, not the sanitizer build's (whose DWARF unwinding would slow libFuzzer);
# an allocation above -rss_limit_mb (2 GB) counts as a failure (malloc limit).
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$SRC/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
"$FZ" "$T/work" "$SRC/tests/fuzz/seeds" "$SRC/scenarios" "$SRC/tests/fault/corpus" \
    -dict="$T/scenario.dict" -seed=1 -runs="$RUNS" -max_total_time=90 -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$T/artifacts/" \
    > "$T/fuzz.log" 2>&1
rc=$?
check "libFuzzer ends cleanly (exit $rc; log $T/fuzz.log): $(grep -m1 -E 'ERROR|SUMMARY|Invariant|fuzz_scenario:' "$T/fuzz.log")" \
    test $rc -eq 0
check "no crash artifact: $(ls "$T/artifacts" | head -3)" test -z "$(ls "$T/artifacts")"
check "the seeds were replayed (INITED line)" grep -q 'INITED' "$T/fuzz.log"
# -runs bounds the work (reproducible); -max_total_time only guards a very slow machine.
done_runs=$(grep -oE 'Done [0-9]+ runs' "$T/fuzz.log" | grep -oE '[0-9]+')
check "libFuzzer finished its runs (done: ${done_runs:-none} of $RUNS)" test "${done_runs:-0}" -gt 0
grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec|cov:' "$T/fuzz.log" | tail -3
finish
