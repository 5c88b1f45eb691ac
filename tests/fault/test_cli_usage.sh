# test_cli_usage.sh — the lasr executable's usage errors and help, from the option tables
# (src/app/cli_table.c): an unknown or misplaced option is exit 2 with one error line that
# names it and nothing written; `lasr COMMAND --help` exits 0 and lists exactly the options
# that `lasr --help` attributes to that command.
source "$(dirname "$0")/../common/testlib.sh"
SC=$SRC/scenarios/mesh_cube100.yaml

# expect_usage DESC NEEDLE lasr-args...: exit 2, one "lasr: error:" line holding NEEDLE.
expect_usage() {
    local desc=$1 needle=$2; shift 2
    (cd "$T" && "$LASR_BIN" "$@" > "$T/stdout" 2> "$T/err"); local rc=$?
    check "$desc: exit 2 (got $rc)" test $rc -eq 2
    check "$desc: one error line naming '$needle' in: $(cat "$T/err")" \
        test "$(grep -c "^lasr: error: .*$needle" "$T/err")" -eq 1
    check "$desc: nothing on stdout" test ! -s "$T/stdout"
}

expect_usage "unknown option" "unknown option '--bogus'" check "$SC" --bogus
expect_usage "unknown option before the file" "unknown option '--frobnicate'" mesh --frobnicate "$SC" -o "$T/m1"
check "unknown option: no folder" test ! -e "$T/m1"
expect_usage "option of another command" "--restart: not an option of lasr sweep" sweep x.yaml --restart "$T/r"
expect_usage "-o refused by check" "-o: not an option of lasr check" check "$SC" -o "$T/c1"
check "check -o: no folder" test ! -e "$T/c1"
expect_usage "-j refused by run" "-j: not an option of lasr run" run "$SC" -j 2
expect_usage "missing value" "-o needs a folder" mesh "$SC" -o
expect_usage "bad -j" "-j needs a number of processes 1..1024" sweep x.yaml -j 0
expect_usage "bad --progress" "--progress sometimes: expected auto, always or never" run "$SC" --progress sometimes
expect_usage "second positional" "unexpected argument 'b.yaml'" check a.yaml b.yaml
check "no default out/ folder from any usage error" test ! -e "$T/out"

# The global help attributes each option to its commands; each command's help lists
# exactly those (the same table drives both).
"$LASR_BIN" --help > "$T/help"; check "--help exits 0" test $? -eq 0
for cmd in run check mesh study sweep describe; do
    "$LASR_BIN" $cmd --help > "$T/help_$cmd"; rc=$?
    check "$cmd --help exits 0" test $rc -eq 0
    check "$cmd --help shows the synopsis" grep -q "^  lasr $cmd " "$T/help_$cmd"
    # option entries of the global help, "  -o, --output DIR   doc... (run, mesh, ...)",
    # joined with their continuation lines
    want=$(awk '/^options:/{o=1;next} o&&/^$/{o=0} o{if ($0 ~ /^  -/) {if (r) print r; r=$0} else {sub(/^ +/, ""); r=r " " $0}}
                END{if (r) print r}' "$T/help" |
           grep -E "\(([a-z]+, )*$cmd(, [a-z]+)*\)$" | sed -E 's/^  (-[^ ,]+(, --[^ ]+)?|--[^ ]+).*/\1/' | sort)
    got=$(grep -E '^  -' "$T/help_$cmd" | sed -E 's/^  (-[^ ,]+(, --[^ ]+)?|--[^ ]+).*/\1/' | sort)
    check "$cmd --help lists the options --help gives it: want [$want] got [$got]" test "$want" = "$got"
    check "$cmd takes --help at least" test -n "$got"
done
"$LASR_BIN" check "$SC" --set specimen.shape=prism -q > "$T/stdout" 2>&1
check "a valid line still runs (check -q --set)" test $? -eq 0
finish
