"""test_coupled_gold.py — regression of the small coupled scene against its gold series.

tests/regress/gold/coupled_small.csv was produced by this code (see the commit that last
changed it for why the answers changed).  Tolerances per column: rtol 1e-4 plus atol
1e-10 for strains and 1e-8 for the chemistry columns.  The scene integrates the chemistry
at CVODE rtol 1e-6, so a change inside the integrator (its step sequence, where it stops)
moves the curves by up to ~10 rtol; 1e-4 is above that and below any change of model,
coupling rule or mesostructure, which move them by per cents.  Also: the same seed gives the same bytes (two runs, every
column but wall_s), a different seed gives a different mesostructure.
Update mode: LASR_UPDATE_GOLD=1 rewrites the gold file from the current build.
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")
gold = os.path.join(SRC, "tests/regress/gold/coupled_small.csv")
a, b, c = (os.path.join(TMP, x) for x in ("a", "b", "c"))
for o, extra in ((a, []), (b, []), (c, ["--set", "mesostructure.seed=8"])):
    run(["run", scene, "-o", o, "--quiet", "--set", "output.fields=false"] + extra, check, o)

if os.environ.get("LASR_UPDATE_GOLD") == "1":
    shutil.copy(os.path.join(a, "series.csv"), gold)
    print("gold file rewritten:", gold)

def strip_wall(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return [",".join(l.split(",")[:-1]) for l in lines]

check(strip_wall(os.path.join(a, "series.csv")) == strip_wall(os.path.join(b, "series.csv")),
      "same seed, same bytes (series.csv without wall_s)")
check(strip_wall(os.path.join(a, "series.csv")) != strip_wall(os.path.join(c, "series.csv")),
      "another seed gives another series")

got, want = series(a), series(gold) if os.path.exists(gold) else {}
check(bool(want), "gold file exists: " + gold)
for col, atol in (("t_days", 0), ("T_C", 0), ("rh", 0), ("reaction_degree", 1e-8),
                  ("imbibed_water_kg_m3", 1e-8), ("eps_axial", 1e-10), ("eps_lateral", 1e-10),
                  ("eps_vol", 1e-10)):
    if col not in want:
        check(False, "gold column %s" % col)
        continue
    check(len(got[col]) == len(want[col]), "%s: %d rows" % (col, len(want[col])))
    bad = [(g, w) for g, w in zip(got[col], want[col]) if abs(g - w) > atol + 1e-4 * abs(w)]
    check(not bad, "%s within rtol 1e-4 + atol %g of gold (first misses: %s)" % (col, atol, bad[:3]))
check.finish()
