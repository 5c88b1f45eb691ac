# test_sweep_run.sh — `lasr sweep` end to end on a small chemistry-only scene:
# serial, -j 2 and mpirun -np 2 give the same sweep.csv (apart from wall_s); resume
# reruns only the unfinished variant; an out-of-range variant fails alone (exit code 2
# in its row, sweep exit code 3); bad sweep files write nothing (exit 2).
source "$LASR_SOURCE_DIR/tests/common/testlib.sh"
cd "$T"
cat > base.yaml <<'YAML'
physics: {mechanics: none, chemistry: true}
specimen: {shape: prism, size_mm: [40, 40, 40]}
mesostructure: {d_min_mm: 6, d_max_mm: 12, seed: 1}
time: {end_days: 300, output_interval_days: 10}
environment: {temperature_C: 38, relative_humidity: 1}
asr: {alkali_kg_m3: 6}
YAML
cat > sw.yaml <<'YAML'
base: base.yaml
grid:
  environment.temperature_C: [23, 38, 60]
  asr.alkali_kg_m3: [5, 7]
seeds: 2
set: {output.plot: false}
YAML
# sweep.csv without its last column (wall_s), via the csv module (messages are quoted)
strip() { python3 -c 'import csv,sys; [print(r[:-1]) for r in csv.reader(open(sys.argv[1]))]' "$1"; }
col() { python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(" ".join(x[sys.argv[2]] for x in r))' "$1" "$2"; }
jkey() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); [d:=d[k] for k in sys.argv[2].split(".")]; print(d)' "$1" "$2"; }

"$LASR_BIN" sweep sw.yaml -o serial -q; rc=$?
check "serial sweep exits 0" [ $rc -eq 0 ]
check "12 rows + header" [ "$(wc -l < serial/sweep.csv)" -eq 13 ]
check "every variant ok" [ "$(col serial/sweep.csv status)" = "$(echo ok ok ok ok ok ok ok ok ok ok ok ok)" ]
# The grid order: temperature outermost, seed innermost.
check "grid order" [ "$(col serial/sweep.csv environment.temperature_C)" = "23 23 23 23 38 38 38 38 60 60 60 60" ]
check "seed column" [ "$(col serial/sweep.csv mesostructure.seed)" = "1 2 1 2 1 2 1 2 1 2 1 2" ]
# Each variant's folder holds a normal run whose scenario got the override: the
# temperature in series.csv is the swept one.
check "variant folder = run output" [ -f serial/v005_environment.temperature_C=38_asr.alkali_kg_m3=5_mesostructure.seed=2/series.csv ]
check "override reached the run" [ "$(awk -F, 'NR==2{print $2}' serial/v008_environment.temperature_C=60_asr.alkali_kg_m3=5_mesostructure.seed=1/series.csv)" = 60 ]
# Final values are copied from the variant's summary.json.
check "final reaction degree copied" [ "$(col serial/sweep.csv final_reaction_degree | cut -d' ' -f3)" = \
    "$(jkey serial/v002_environment.temperature_C=23_asr.alkali_kg_m3=7_mesostructure.seed=1/summary.json final.reaction_degree)" ]
# The fit is of the expansion estimate (alkali above threshold) and succeeded.
check "fit of eps_free_est" [ "$(col serial/sweep.csv fit_of | tr ' ' '\n' | sort -u)" = eps_free_est ]
check "fits ok" [ "$(col serial/sweep.csv fit_status | tr ' ' '\n' | sort -u)" = ok ]
# Arrhenius: a temperature sweep gives activation energies; higher T reacts faster so
# both times fall with T and the apparent energies are positive.
check "arrhenius groups" [ "$(jkey serial/summary.json arrhenius.n_groups)" -eq 4 ]
check "positive Ea of tau_l" python3 -c "import json; d=json.load(open('serial/summary.json'))['arrhenius']; assert d['Ea_tau_l_kJ_mol']['min'] > 0"
check "sweep.gp written" [ -s serial/sweep.gp ]
check "summary counts" [ "$(jkey serial/summary.json n_ok)" -eq 12 ]

"$LASR_BIN" sweep sw.yaml -o par -j 2 -q; rc=$?
check "-j 2 exits 0" [ $rc -eq 0 ]
check "-j 2 sweep.csv = serial" [ "$(strip par/sweep.csv)" = "$(strip serial/sweep.csv)" ]

if command -v mpirun >/dev/null; then
    timeout 300 mpirun --allow-run-as-root --oversubscribe -np 2 "$LASR_BIN" sweep sw.yaml -o mpi -q; rc=$?
    check "mpirun -np 2 exits 0" [ $rc -eq 0 ]
    check "mpirun sweep.csv = serial" [ "$(strip mpi/sweep.csv)" = "$(strip serial/sweep.csv)" ]
else
    echo "SKIP: mpirun not found: the MPI sweep is not tested (neither pass nor fail)"
fi

# Resume: drop one variant's summary.json (an interrupted run); the re-run runs that
# one only and leaves the others' files untouched.
v=serial/v003_environment.temperature_C=23_asr.alkali_kg_m3=7_mesostructure.seed=2
other=serial/v004_environment.temperature_C=38_asr.alkali_kg_m3=5_mesostructure.seed=1
before=$(stat -c %Y.%y "$other/summary.json")
rm "$v/summary.json"
"$LASR_BIN" sweep sw.yaml -o serial -q; rc=$?
check "resume exits 0" [ $rc -eq 0 ]
check "resume ran one" [ "$(jkey serial/summary.json n_run)" -eq 1 ]
check "resume skipped eleven" [ "$(jkey serial/summary.json n_skipped)" -eq 11 ]
check "the dropped one is back" [ -f "$v/summary.json" ]
check "the others untouched" [ "$(stat -c %Y.%y "$other/summary.json")" = "$before" ]
check "resumed sweep.csv = serial" [ "$(strip serial/sweep.csv)" = "$(strip par/sweep.csv)" ]

# An isolated failing variant: alkali 200 is out of the schema's range.
cat > bad.yaml <<'YAML'
base: base.yaml
list:
  - {asr.alkali_kg_m3: 5}
  - {asr.alkali_kg_m3: 200}
  - {asr.alkali_kg_m3: 7}
set: {output.plot: false}
YAML
"$LASR_BIN" sweep bad.yaml -o bad -q 2> bad.err; rc=$?
check "a failed variant makes exit code 3" [ $rc -eq 3 ]
check "statuses" [ "$(col bad/sweep.csv status)" = "ok failed ok" ]
check "exit codes" [ "$(col bad/sweep.csv exit_code)" = "0 2 0" ]
check "message recorded" grep -q "must be at most 100" bad/sweep.csv
check "message printed once" [ "$(grep -c 'must be at most 100' bad.err)" -eq 1 ]
check "failed variant has no fit" [ "$(col bad/sweep.csv eps_inf | cut -d' ' -f2)" = "" ]

# Bad sweep input: exit 2, nothing written.
printf 'base: base.yaml\ngrid: {asr.alkali: [1, 2]}\n' > unknown.yaml
"$LASR_BIN" sweep unknown.yaml -o none1 -q 2> err1; rc=$?
check "unknown key: exit 2" [ $rc -eq 2 ]
check "unknown key: file:line:col" grep -q "unknown.yaml:2:8: grid: unknown scenario key 'asr.alkali'" err1
check "unknown key: nothing written" [ ! -e none1 ]
printf 'base: no_such_base.yaml\ngrid: {asr.alkali_kg_m3: [1, 2]}\n' > nobase.yaml
"$LASR_BIN" sweep nobase.yaml -o none2 -q 2> err2; rc=$?
check "missing base: exit 2, named" [ $rc -eq 2 ] && grep -q "no_such_base.yaml" err2
check "missing base: nothing written" [ ! -e none2 ]
printf 'base: base.yaml\ngrid: {asr.alkali_kg_m3: [1, 2]}\nset: {time.end_days: -1}\n' > badset.yaml
"$LASR_BIN" sweep badset.yaml -o none3 -q 2> err3; rc=$?
check "bad common set: exit 2, nothing written" [ $rc -eq 2 ] && [ ! -e none3 ]
finish
