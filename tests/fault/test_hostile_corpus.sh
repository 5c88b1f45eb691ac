# test_hostile_corpus.sh — every file of tests/fault/corpus/ (listed with its expected
# position and message in tests/fault/corpus/README.md), plus generated cases that are
# not worth committing (a > 4 MiB file, a folder, a missing path, hostile --set values),
# given to `lasr check` and to `lasr mesh -o DIR`.  Each must give exit code 2 (not a
# signal, not a sanitizer abort, not a hang: 60 s limit), exactly one line on stderr,
# "lasr: error: <file>:<line>:<col>: " (or "<path>: " for path-level problems) with
# the README's fragment, and no output folder.
source "$(dirname "$0")/../common/testlib.sh"
CORPUS=$SRC/tests/fault/corpus
TABLE=$CORPUS/README.md

# Cases run 4 at a time (each process mostly waits on the dynamic loader); the
# checks then read the recorded exit codes and stderr in order.
mkdir -p "$T/res" "$T/out"
CASES=()
# expect_fail NAME PREFIX FRAGMENT SCENARIO [lasr args...]
expect_fail() {
    local name=$1 prefix=$2 frag=$3 scn=$4; shift 4
    CASES+=("$name")
    printf '%s\n' "$prefix" > "$T/res/$name.prefix"
    printf '%s\n' "$frag" > "$T/res/$name.frag"
    while [ "$(jobs -rp | wc -l)" -ge 4 ]; do wait -n; done
    (
        for cmd in check mesh; do
            extra=()
            [ $cmd = mesh ] && extra=(-o "$T/out/$name.$cmd")
            timeout 60 "$LASR_BIN" $cmd "$scn" "$@" "${extra[@]}" < /dev/null > /dev/null \
                2> "$T/res/$name.$cmd.err"
            echo $? > "$T/res/$name.$cmd.rc"
        done
    ) &
}

evaluate() {
    local name=$1 prefix frag rc err
    prefix=$(cat "$T/res/$name.prefix"); frag=$(cat "$T/res/$name.frag")
    for cmd in check mesh; do
        rc=$(cat "$T/res/$name.$cmd.rc"); err="$T/res/$name.$cmd.err"
        check "$name/$cmd: exit code 2 (got $rc$( [ "$rc" -gt 128 ] && echo ": signal $((rc-128))"))" \
            test "$rc" -eq 2
        check "$name/$cmd: one line on stderr, got: $(head -c 2000 "$err")" test "$(wc -l < "$err")" -eq 1
        check "$name/$cmd: starts 'lasr: error: $prefix' in: $(head -c 300 "$err")" \
            grep -qF -- "lasr: error: $prefix" "$err"
        check "$name/$cmd: fragment '$frag' in: $(head -c 300 "$err")" grep -qF -- "$frag" "$err"
        check "$name/$cmd: nothing written" test ! -e "$T/out/$name.$cmd"
    done
}

# The table: | `file` | line:col or path | `fragment` |
listed=0
while IFS='|' read -r _ file where frag _; do
    file=$(echo "$file" | sed 's/^ *`//; s/` *$//')
    where=$(echo "$where" | tr -d ' ')
    frag=$(echo "$frag" | sed 's/^ *`//; s/` *$//')
    path=$CORPUS/$file
    check "README lists an existing file: $file" test -f "$path"
    if [ "$where" = path ]; then prefix="$path: "; else prefix="$path:$where: "; fi
    expect_fail "$file" "$prefix" "$frag" "$path"
    listed=$((listed + 1))
done < <(grep -E '^\| `[^`]+` \|' "$TABLE")
n_files=$(find "$CORPUS" -type f ! -name README.md | wc -l)
check "every corpus file is in the README table ($listed rows, $n_files files)" test "$listed" -eq "$n_files"
check "the corpus holds at least 50 files" test "$n_files" -ge 50

# Generated: larger than the 4 MiB limit (valid YAML: comments after one good key).
big=$T/huge.yaml
{ echo "specimen:"; echo "  shape: prism"; yes '# padding padding padding padding padding padding' | head -c 4300000; } > "$big"
expect_fail huge "$big:1:1: " "scenario larger than" "$big"
# Exactly at the limit is still read (then fails on its content, not its size).
lim=$T/limit.yaml
{ printf 'bogus: 1\n'; yes '#' | head -c $((4 * 1024 * 1024 - 9)); } > "$lim"
check "the 4 MiB file is exactly 4 MiB" test "$(stat -c %s "$lim")" -eq $((4 * 1024 * 1024))
expect_fail limit "$lim:1:1: " "unknown key 'bogus'" "$lim"
# A folder, a missing path, a path through a file, an unreadable device.
mkdir -p "$T/a_folder.yaml"
expect_fail folder "$T/a_folder.yaml: " "cannot read the scenario" "$T/a_folder.yaml"
expect_fail missing "$T/missing.yaml: " "cannot open the scenario" "$T/missing.yaml"
expect_fail notdir "$big/x.yaml: " "cannot open the scenario" "$big/x.yaml"
expect_fail devnull "/dev/null:1:1: " "the scenario is empty" /dev/null

# Hostile --set values on a good scenario.
good=$SRC/scenarios/mesh_cube100.yaml
expect_fail set_nan "--set mesostructure.d_max_mm=.nan: " "NaN and infinities" "$good" --set mesostructure.d_max_mm=.nan
expect_fail set_alias "--set specimen.shape=*a:1:1: " "YAML aliases" "$good" --set 'specimen.shape=*a'
expect_fail set_tag "--set mesostructure.seed=!!str 5:1:1: " "YAML tags" "$good" --set 'mesostructure.seed=!!str 5'
expect_fail set_deep "--set specimen.size_mm=" "nesting deeper than 64 levels" "$good" \
    --set "specimen.size_mm=$(printf '[%.0s' $(seq 100))"
expect_fail set_syntax "--set specimen.size_mm=[1, 2:2:1: " "YAML syntax error" "$good" --set 'specimen.size_mm=[1, 2'
expect_fail set_count "--set mesostructure.d_min_mm=0.001: " "particles" "$good" --set mesostructure.d_min_mm=0.001
expect_fail set_ctrl "--set specimen.shape=a?b:1:2: " "control characters are not allowed" "$good" --set "specimen.shape=a$(printf "\x1b")b"
wait
for name in "${CASES[@]}"; do evaluate "$name"; done
finish
