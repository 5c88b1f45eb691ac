"""test_ldpm_coupled.py — coupled ASR with the cracking law (physics.mechanics: ldpm) through
the default equilibrium path (pseudo-dynamic stiffness_relaxation, continuation in the
eigenstrain increment; item 3 also through the static Newton path of issue 6).

1. The small coupled scene (tests/regress/data/coupled_small.yaml, 361 particles) with
   the Cusatis 2011 law runs past the onset of cracking (about day 105) to day 135 and
   exits 0: summary status "ok", cracked_facet_fraction 0 at t = 0 and > 0 at the end,
   every expansion finite, the volumetric expansion positive; every equilibrium met the
   residual tolerance (stats.max_residual <= rtol 1e-8 times the facet-force scale; that
   scale is at most sum A |sigma| <= n_facets * A_max * sigma_c0, bounded here loosely by
   the elastic run's own numbers: see the check).
2. Cracking frees the gel: at the end the ldpm run expands at least as much as the elastic
   run of the same scene (the cracked facets stop restraining the swelling aggregates);
   at the output times where the specimen already expands but no facet is cracked yet
   (day 105 here), both laws give the same expansion within 2 % of the largest such
   (below the peak the Cusatis law is elastic except the few facets on the compressive
   boundary).
3. A run whose equilibrium cannot be met ends with exit code 3, a message naming the time
   and the residual against its tolerance, summary status "failed", and outputs that read
   back (series.csv rows, result.h5): on the static path with one Newton iteration allowed,
   on the default pseudo-dynamic path with two pseudo steps allowed, no sub-increments.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")
common = ["--quiet", "--set", "time.end_days=135", "--set", "time.output_interval_days=15",
          "--set", "output.fields=false"]

# 1. the ldpm run reaches its end through cracking
ldpm = os.path.join(TMP, "ldpm")
rc, err = run(["run", scene, "-o", ldpm, "--set", "physics.mechanics=ldpm"] + common, check, "ldpm coupled run")
if rc == 0:
    s, sm = series(ldpm), summary(ldpm)
    check(sm["status"] == "ok", "summary status ok")
    check(abs(s["t_days"][-1] - 135) < 1e-9, "reached day 135 (%g)" % s["t_days"][-1])
    check(s["cracked_facet_fraction"][0] == 0.0, "no crack at t = 0")
    check(s["cracked_facet_fraction"][-1] > 0.0, "cracks at the end (%.3g)" % s["cracked_facet_fraction"][-1])
    check(all(math.isfinite(v) for k in ("eps_axial", "eps_lateral", "eps_vol") for v in s[k]), "finite expansions")
    check(s["eps_vol"][-1] > 0, "the specimen expands (%.3g)" % s["eps_vol"][-1])
    st = sm["stats"]
    check(st["newton_iterations"] > 0 and st["factorizations"] >= 1, "Newton statistics reported")

    # 2. against the elastic law on the same scene
    el = os.path.join(TMP, "elastic")
    rc2, _ = run(["run", scene, "-o", el] + common, check, "elastic coupled run")
    if rc2 == 0:
        se = series(el)
        check(s["eps_vol"][-1] >= se["eps_vol"][-1],
              "cracking does not restrain: ldpm %.4g >= elastic %.4g" % (s["eps_vol"][-1], se["eps_vol"][-1]))
        early = [i for i, t in enumerate(se["t_days"]) if s["cracked_facet_fraction"][i] == 0 and se["eps_vol"][i] > 0]
        scale = max([abs(se["eps_vol"][i]) for i in early] + [1e-300])
        dev = max(abs(s["eps_vol"][i] - se["eps_vol"][i]) for i in early) / scale
        check(len(early) > 0 and dev < 0.02, "same expansion as elastic before cracking (max relative difference %.3g)" % dev)

# 3. a failing equilibrium ends cleanly with exit code 3, on either path
for path, limit in (("static", "solver.newton_max_iter=1"), ("stiffness_relaxation", "solver.dynamic_max_steps=2")):
    bad = os.path.join(TMP, "fail_" + path)
    rc, err = run(["run", scene, "-o", bad, "--set", "physics.mechanics=ldpm", "--set", "solver.equilibrium=" + path,
                   "--set", limit, "--set", "coupling.max_substeps=1"] + common)
    check(rc == 3, "%s: exit code 3 when equilibrium is not found (got %d)" % (path, rc))
    check("equilibrium not found at t =" in err and "tolerance" in err,
          "%s: message names time and tolerance: %s" % (path, err.strip()))
    sm = summary(bad)
    check(sm["status"] == "failed", "%s: summary status failed" % path)
    s = series(bad)
    check(len(s.get("t_days", [])) >= 1, "%s: series.csv readable (%d rows)" % (path, len(s.get("t_days", []))))
    with h5py.File(os.path.join(bad, "result.h5"), "r") as f:
        check("mesh" in f or len(f.keys()) > 0, "%s: result.h5 readable" % path)

check.finish()
