# test_bad_input.sh — bad input to `lasr check` and `lasr mesh`: exit code 2, one error
# on stderr naming file:line:column (or the --set argument) and the key, and no output
# folder created.  Also usage errors and the refusal to overwrite a finished run.
source "$(dirname "$0")/../common/testlib.sh"
SC=$SRC/scenarios/mesh_cube100.yaml

# expect_bad NAME YAML NEEDLE [extra lasr args...]
expect_bad() {
    local name=$1 yaml=$2 needle=$3; shift 3
    printf '%b' "$yaml" > "$T/$name.yaml"
    local cmds="check mesh"
    [ -n "${MESH_ONLY:-}" ] && cmds=mesh
    for cmd in $cmds; do
        local out="$T/out_$name_$cmd"
        if [ $cmd = mesh ]; then set -- "$@" -o "$out"; fi
        "$LASR_BIN" $cmd "$T/$name.yaml" "$@" 2> "$T/err" > /dev/null
        local rc=$?
        check "$name/$cmd: exit code 2 (got $rc)" test $rc -eq 2
        check "$name/$cmd: message '$needle' in: $(cat "$T/err")" grep -qF -- "$needle" "$T/err"
        check "$name/$cmd: exactly one error line" test "$(grep -c 'lasr: error:' "$T/err")" -eq 1
        check "$name/$cmd: nothing written" test ! -e "$out"
        if [ $cmd = mesh ]; then set -- "${@:1:$(($#-2))}"; fi
    done
}

F="$T"
expect_bad unknown   'specimen:\n  shape: prism\n  colour: red\n' "$F/unknown.yaml:3:3: unknown key 'specimen.colour'"
expect_bad type      'mesostructure:\n  d_max_mm: [1, 2]\n' "$F/type.yaml:2:13: mesostructure.d_max_mm: expected a number"
expect_bad range     'mesostructure:\n  fuller_exponent: 7\n' "$F/range.yaml:2:20: mesostructure.fuller_exponent: value 7 must be at most 2.5"
expect_bad order     'mesostructure:\n  d_min_mm: 13\n  d_max_mm: 12\n' "$F/order.yaml:2:13: mesostructure.d_min_mm: d_min_mm = 13 exceeds d_max_mm = 12"
expect_bad small     'specimen:\n  shape: cylinder\n  diameter_mm: 14\n  height_mm: 100\n' "$F/small.yaml:3:16: specimen.diameter_mm: the specimen (smallest dimension 14 mm) must be larger than"
expect_bad syntax    'specimen:\n  shape: [prism\n' "$F/syntax.yaml:3:1: YAML syntax error"
expect_bad dup       'physics:\n  mechanics: none\n  mechanics: elastic\n' "$F/dup.yaml:3:3: duplicated key 'physics.mechanics'"
expect_bad setbad    'specimen:\n  shape: prism\n' "--set mesostructure.seed=-1: mesostructure.seed: value -1 must be at least 0" --set mesostructure.seed=-1
expect_bad setunk    'specimen:\n  shape: prism\n' "--set material.E=1: unknown key 'material.E'" --set material.E=1
expect_bad empty     '' "$F/empty.yaml:1:1: the scenario is empty"
expect_bad binary    '\x00\x01\x02\xff' "$F/binary.yaml:1:1: the file holds NUL bytes"
expect_bad utf8      'specimen:\n  shape: \xff\xfe\n' "$F/utf8.yaml"
# A fraction that cannot be packed: placement jams, exit 2, no folder.
MESH_ONLY=1 expect_bad jam       'specimen:\n  size_mm: [40, 40, 40]\nmesostructure:\n  d_min_mm: 6\n  d_max_mm: 8\n  air_fraction: 0\n  cement_kg_m3: 150\n  water_cement_ratio: 0.3\n  placement_gap: 0.5\n  max_attempts: 2000\n' "placement jammed"
expect_bad dense     'mesostructure:\n  d_min_mm: 0.5\n  d_max_mm: 12\n  cement_kg_m3: 150\n  water_cement_ratio: 0.3\n  air_fraction: 0\n' "cannot be packed by random placement"

"$LASR_BIN" check "$T/missing.yaml" 2> "$T/err"; rc=$?
check "missing file: exit 2" test $rc -eq 2
check "missing file: message" grep -qF "$T/missing.yaml: cannot open the scenario" "$T/err"
"$LASR_BIN" frobnicate 2> /dev/null; check "unknown command: exit 2" test $? -eq 2
"$LASR_BIN" check "$SC" --bogus 2> /dev/null; check "unknown option: exit 2" test $? -eq 2
"$LASR_BIN" mesh 2> /dev/null; check "missing scenario: exit 2" test $? -eq 2
"$LASR_BIN" 2> /dev/null; check "no command: exit 2" test $? -eq 2

# A finished run is not overwritten without --force; with --force it is.
"$LASR_BIN" mesh "$SC" -o "$T/done" --quiet; check "mesh ok" test $? -eq 0
before=$(stat -c %Y "$T/done/summary.json")
"$LASR_BIN" mesh "$SC" -o "$T/done" --quiet 2> "$T/err"; rc=$?
check "refuses to overwrite a finished run: exit 2" test $rc -eq 2
check "refusal names --force" grep -qF -- "--force" "$T/err"
"$LASR_BIN" mesh "$SC" -o "$T/done" --quiet --force; check "--force overwrites" test $? -eq 0
check "summary.json present after --force" test -s "$T/done/summary.json"

# --help lists only the commands that exist.
"$LASR_BIN" --help > "$T/help"
for c in run check mesh study describe; do check "--help lists $c" grep -q "lasr $c" "$T/help"; done
check "--help lists sweep" grep -q "lasr sweep" "$T/help"
"$LASR_BIN" --version | grep -qE '^lasr [0-9]+\.[0-9]+\.[0-9]+$'; check "--version" test $? -eq 0
finish
