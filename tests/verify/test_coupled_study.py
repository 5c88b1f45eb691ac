"""test_coupled_study.py — `lasr study` of a coupled scene.

study.csv lists the reference (level 0, error 0) and one row per ladder level; each
level's error must equal the relative L2 error of its eps_vol curve against the
reference's, recomputed here from the level folders' series.csv (identity, rtol 1e-6
for the 10-digit CSV rounding).  The error is small for every level of this elastic scene
(below 1e-3: with a linear facet law the state at an output time does not depend on the
step path, only on the chemistry's accuracy), and study.gp is written.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series

check = Checks()
fresh_tmp()
out = os.path.join(TMP, "study")
run(["study", os.path.join(SRC, "tests/regress/data/coupled_small.yaml"), "-o", out, "--quiet",
     "--set", "time.end_days=120"], check, "lasr study")
rows = list(csv.DictReader(open(os.path.join(out, "study.csv"))))
check(list(rows[0].keys()) == ["level", "parameter", "value", "error", "wall_s"], "study.csv columns")
check(len(rows) == 7, "reference + 6 levels (%d rows)" % len(rows))
check(rows[0]["parameter"] == "reference" and float(rows[0]["error"]) == 0.0, "level 0 is the reference")
ref = series(os.path.join(out, "level_00"))["eps_vol"]
for r in rows[1:]:
    cur = series(os.path.join(out, "level_%02d" % int(r["level"])))["eps_vol"]
    num = sum((a - b) ** 2 for a, b in zip(cur, ref))
    den = sum(b * b for b in ref)
    err = math.sqrt(num / den)
    got = float(r["error"])
    check(abs(got - err) <= 1e-6 * err + 1e-12, "level %s: error %g = recomputed %g" % (r["level"], got, err))
    check(0 <= got < 1e-3, "level %s error %g below 1e-3" % (r["level"], got))
    check(float(r["wall_s"]) > 0, "level %s wall time positive" % r["level"])
check(os.path.exists(os.path.join(out, "study.gp")), "study.gp written")
check.finish()
