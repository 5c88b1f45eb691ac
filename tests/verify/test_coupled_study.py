"""test_coupled_study.py — `lasr study` of a coupled scene with the elastic law
(tests/regress/data/coupled_small.yaml to day 120; study_plan.c, study_coupled.c).

1. study.csv has the interface.md columns `level, parameter, value, error, wall_s` first,
   then `status, t_days`; the rows are the reference (level 0, error 0), the default (the
   scene as given), three settings of each of the coupling-increment and CVODE-tolerance
   ladders (coarsest first, the values of study_plan.c's banner) and three combined steps;
   no solver.dynamic_rtol ladder and no static row (the elastic law's path is static) and no
   d_min rows although study.d_min_ladder is on (2 d0 = 16 mm and 1.5 d0 = 12 mm are not
   below d_max = 12 mm: the ladder has no settings).
2. Identity: every row's error equals the relative L2 error of its eps_vol curve against the
   reference's, recomputed here from the level folders' series.csv (rtol 1e-6: the CSV's
   10-digit rounding), and summary.json study.default_error is the default row's.
3. Convergence toward the reference: with the other parameters held at their references,
   the error of each ladder falls with every refinement — the CVODE ladder and the combined
   ladder strictly; the increment ladder strictly or within a floor of 1e-7 (with the
   elastic law the state at an output time does not depend on the step path: the step only
   moves CVODE's stopping times, so this ladder's error is of the order of the reference
   chemistry's own error at rtol 1e-9, far below the CVODE ladder's).  The increment
   ladder's errors stay below 1e-6, i.e. no CVODE error floor (the scene's rtol 1e-6) masks
   them, which was the issue with ladders held at the scene's defaults.
4. study.gp draws one curve per ladder with rows, the combined ladder and the default
   point, and no curve (no legend entry) for the ladders without rows (d_min, requested but
   empty; dynamic_rtol; the static row).
5. A study whose reference fails stops: the elastic law on a pseudo-dynamic path with two
   pseudo steps per equilibrium and no sub-increments exits with code 3, summary status
   failed.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import Checks, SRC, TMP, fresh_tmp, run
from studytest import COLUMNS, decreasing, header, ladder, recomputed, rows

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")
out = os.path.join(TMP, "study")
rc, _ = run(["study", scene, "-o", out, "--quiet", "--set", "time.end_days=120", "--set", "study.d_min_ladder=true"],
            check, "lasr study")
if rc == 0:
    # 1. columns and rows
    table = rows(out)
    check(header(out)[:5] == ["level", "parameter", "value", "error", "wall_s"], "first five columns: the contract")
    check(header(out) == COLUMNS, "study.csv columns %s" % header(out))
    check(len(table) == 11, "reference + default + 3 + 3 + 3 combined (%d rows)" % len(table))
    check(table[0]["parameter"] == "reference" and float(table[0]["error"]) == 0.0, "level 0 is the reference")
    check(table[1]["parameter"] == "default", "level 1 is the default")
    inc = ladder(table, "coupling.max_eigenstrain_increment")
    cvode = ladder(table, "solver.cvode_rtol")
    comb = ladder(table, "combined")
    check([float(r["value"]) for r in inc] == [1e-4, 5e-5, 2.5e-5], "increment ladder values")
    check([float(r["value"]) for r in cvode] == [1e-3, 1e-4, 1e-5], "cvode_rtol ladder values")
    check([float(r["value"]) for r in comb] == [1, 2, 3], "combined steps 1..3")
    check(not ladder(table, "solver.dynamic_rtol") and not ladder(table, "solver.equilibrium=static"),
          "no pseudo-dynamic rows on the elastic (static) path")
    check(not ladder(table, "mesostructure.d_min_mm"), "no d_min rows")
    check(all(r["status"] == "ok" and abs(float(r["t_days"]) - 120) < 1e-9 for r in table), "every row ok to day 120")

    # 2. identity of every error with the level folders' series
    for r in table[1:]:
        err, _ = recomputed(out, r["level"])
        got = float(r["error"])
        check(abs(got - err) <= 1e-6 * err + 1e-12, "level %s: error %g = recomputed %g" % (r["level"], got, err))
        check(float(r["wall_s"]) > 0, "level %s wall time positive" % r["level"])
    st = json.load(open(os.path.join(out, "summary.json")))["study"]
    check(st["default_error"] == float(table[1]["error"]), "summary study.default_error %g = default row %s"
          % (st["default_error"], table[1]["error"]))
    check(st["default_wall_s"] > 0 and st["reference_wall_s"] > 0, "default and reference wall times reported")
    check(st["levels"] == len(table) and st["failed_levels"] == 0, "study.levels, study.failed_levels")

    # 3. convergence toward the reference
    e_inc, e_cvode, e_comb = ([float(r["error"]) for r in lad] for lad in (inc, cvode, comb))
    check(decreasing(e_cvode), "cvode_rtol ladder errors decrease: %s" % e_cvode)
    check(decreasing(e_comb), "combined ladder errors decrease: %s" % e_comb)
    check(decreasing(e_inc, floor=1e-7), "increment ladder errors decrease (floor 1e-7): %s" % e_inc)
    check(max(e_inc) < 1e-6, "increment ladder not masked by a CVODE floor: %s < 1e-6" % e_inc)
    check(all(e > 0 and math.isfinite(e) for e in e_inc + e_cvode + e_comb), "every ladder error positive, finite")

    # 4. the plot
    gp = open(os.path.join(out, "study.gp")).read()
    for p in ("coupling.max_eigenstrain_increment", "solver.cvode_rtol", "combined", "default"):
        check("eq '%s'" % p in gp, "study.gp draws %s" % p)
    for p in ("mesostructure.d_min_mm", "solver.dynamic_rtol", "solver.equilibrium=static"):
        check(p not in gp, "study.gp has no entry for %s (no rows)" % p)

# 5. a failed reference stops the study
bad = os.path.join(TMP, "bad")
rc, err = run(["study", scene, "-o", bad, "--quiet", "--set", "time.end_days=120",
               "--set", "solver.equilibrium=dynamic_relaxation", "--set", "solver.dynamic_max_steps=2",
               "--set", "coupling.max_substeps=1"])
check(rc == 3, "failed reference: exit code 3 (got %d): %s" % (rc, err.strip()))
check(os.path.exists(os.path.join(bad, "summary.json")) and
      json.load(open(os.path.join(bad, "summary.json")))["status"] == "failed", "failed reference: summary status failed")
check(not os.path.exists(os.path.join(bad, "study.csv")) or len(rows(bad)) == 0, "failed reference: no study rows")
check.finish()
