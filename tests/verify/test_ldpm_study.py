"""test_ldpm_study.py — `lasr study` of a coupled scene with the cracking law on the default
(pseudo-dynamic) equilibrium path: tests/regress/data/coupled_small.yaml with
physics.mechanics=ldpm to day 150 (cracking from about day 105), two settings per ladder and
only the solver.dynamic_rtol ladder (study.increment_ladder=false, study.cvode_rtol_ladder=false:
the coupling increment and the CVODE tolerance stay at the scene's values in every run, so the
study stays short; test_coupled_study.py covers those ladders and the combined one;
study_plan.c, study_coupled.c).

1. The rows: reference (dynamic_rtol 1e-6), default, the solver.dynamic_rtol ladder (1e-3,
   1e-4) and the static row (the reference settings with solver.equilibrium=static), no
   combined ladder (one ladder only); every error equals the one recomputed from the level
   folders' series.csv over the common output times (rtol 1e-6, the CSV's rounding), and
   summary.json's study.default_error and study.static_error are the rows'.
2. The acceptance of the pseudo-dynamic path: up to the last day the static path reached
   (t_days of its row; past the onset of cracking), the pseudo-dynamic reference agrees with
   the static path within 1 % (relative L2 error of eps_vol), and the default settings agree
   with the reference within 2 % (here the default differs from the reference in
   dynamic_rtol only).
3. The solver.dynamic_rtol ladder converges: its error falls strictly from 1e-3 to 1e-4.
4. A level that fails does not stop the study: with solver.newton_max_iter=1 the static path
   (and only it: the pseudo-dynamic path takes no Newton iterations) fails once the facets
   crack; the study exits 0, the static row has status failed, t_days the last output day it
   reached (before the end), and the error over those days, equal to the recomputed one;
   summary study.failed_levels 1, study.static_status failed, the level's summary.json says
   why.  With every ladder off the reference and the default are the same settings: default
   error exactly 0.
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
common = ["--quiet", "--set", "physics.mechanics=ldpm", "--set", "time.end_days=150"]
out = os.path.join(TMP, "study")
rc, _ = run(["study", scene, "-o", out, "--set", "study.ladder_levels=2", "--set", "study.increment_ladder=false",
             "--set", "study.cvode_rtol_ladder=false"] + common, check, "lasr study (ldpm)")
if rc == 0:
    # 1. rows and identities
    table = rows(out)
    check(header(out) == COLUMNS, "study.csv columns %s" % header(out))
    check([r["parameter"] for r in table] ==
          ["reference", "default"] + ["solver.dynamic_rtol"] * 2 + ["solver.equilibrium=static"],
          "rows: %s" % [r["parameter"] for r in table])
    dyn = ladder(table, "solver.dynamic_rtol")
    check([float(r["value"]) for r in dyn] == [1e-3, 1e-4], "dynamic_rtol ladder values")
    for r in table[1:]:
        err, t_end = recomputed(out, r["level"])
        got = float(r["error"])
        check(abs(got - err) <= 1e-6 * err + 1e-12, "level %s: error %g = recomputed %g" % (r["level"], got, err))
        check(abs(float(r["t_days"]) - t_end) < 1e-9, "level %s: t_days %s = last common day %g"
              % (r["level"], r["t_days"], t_end))
    st = json.load(open(os.path.join(out, "summary.json")))["study"]
    default = table[1]
    static = ladder(table, "solver.equilibrium=static")[0]
    check(st["default_error"] == float(default["error"]), "summary study.default_error is the row's")
    check(st["static_error"] == float(static["error"]), "summary study.static_error is the row's")
    check(st["static_t_days"] == float(static["t_days"]), "summary study.static_t_days is the row's")

    # 2. acceptance
    e_static, e_default = float(static["error"]), float(default["error"])
    check(math.isfinite(e_static) and e_static < 0.01,
          "static path within 1 %% of the pseudo-dynamic reference to day %s: %.3g (%s)"
          % (static["t_days"], e_static, static["status"]))
    check(float(static["t_days"]) > 105, "the static comparison reaches past the onset of cracking (day %s)"
          % static["t_days"])
    check(e_default < 0.02, "default settings within 2 %% of the reference: %.3g" % e_default)

    # 3. the dynamic_rtol ladder
    e_dyn = [float(r["error"]) for r in dyn]
    check(decreasing(e_dyn) and e_dyn[-1] > 0, "dynamic_rtol ladder errors decrease: %s" % e_dyn)

# 4. a failed level is recorded, the study goes on
fail = os.path.join(TMP, "fail")
rc, err = run(["study", scene, "-o", fail, "--set", "solver.newton_max_iter=1", "--set", "study.increment_ladder=false",
               "--set", "study.cvode_rtol_ladder=false", "--set", "study.dynamic_rtol_ladder=false"] + common,
              check, "lasr study with a failing static path")
if rc == 0:
    table = rows(fail)
    check([r["parameter"] for r in table] == ["reference", "default", "solver.equilibrium=static"],
          "rows with every ladder off: %s" % [r["parameter"] for r in table])
    check(float(table[1]["error"]) == 0.0, "default = reference settings: error 0 (%s)" % table[1]["error"])
    static = table[-1]
    err, t_end = recomputed(fail, static["level"])
    check(static["status"] == "failed", "static row status failed (%s)" % static["status"])
    check(float(static["t_days"]) < 150 and abs(float(static["t_days"]) - t_end) < 1e-9,
          "static row t_days %s: the last day reached, before the end" % static["t_days"])
    got = float(static["error"])
    check(math.isnan(got) == math.isnan(err) and (math.isnan(got) or abs(got - err) <= 1e-6 * err + 1e-12),
          "static row error %g = recomputed over the days reached %g" % (got, err))
    st = json.load(open(os.path.join(fail, "summary.json")))
    check(st["status"] == "ok" and st["study"]["failed_levels"] == 1 and st["study"]["static_status"] == "failed",
          "summary: status ok, study.failed_levels 1, study.static_status failed")
    lv = json.load(open(os.path.join(fail, "level_%02d" % int(static["level"]), "summary.json")))
    check(lv["status"] == "failed" and "equilibrium" in lv["message"], "the level's summary.json: failed, %s"
          % lv["message"])
check.finish()
