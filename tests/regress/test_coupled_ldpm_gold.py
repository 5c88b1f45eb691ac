"""test_coupled_ldpm_gold.py — regression of the small coupled scene with the LDPM cracking
law against its gold series (tests/regress/data/coupled_small_ldpm.yaml: the 60 x 60 x 120 mm
prism of coupled_small.yaml, 200 days at 38 degC, equilibrium path stiffness_relaxation, the
default with the cracking law; cracking starts near day 110, half the facets are cracked at
day 200).  Gold: gold/coupled_small_ldpm.csv (series.csv without wall_s) and .json (mesh
counts, equilibrium path); gold/coupled_small_ldpm.provenance says which commit and build
wrote them.  Update mode: LASR_UPDATE_GOLD=1 (tests/regress/regen_gold.sh).

Tolerances follow from the scene's solver tolerances, read from the scene file: dyn =
solver.dynamic_rtol (1e-5; an equilibrium is accepted once its static residual and momentum
are below dyn of the force scale) and cv = solver.cvode_rtol (1e-6).  The coupling step
control (coupling.max_eigenstrain_increment) turns the chemistry into a deterministic step
sequence; a solver perturbation moves the steps only as much as it moves the eigenstrains,
which the measured factors below include.  The factors are how far the gold run is from runs
with a tighter (or looser) solver tolerance, i.e. the gold's own solver error, measured on this
scene (commit 6861096):
  - expansions eps_axial, eps_lateral, eps_vol: rtol 4 (10 dyn + 25 cv) = 5e-4, atol 1e-10.
    dynamic_rtol 1e-6 and 1e-7 move them by at most 6.8e-5 and 9.3e-5 (<= 10 dyn), 3e-5 by
    1.7e-4; cvode_rtol 1e-7 by 2.6e-5 (<= 26 cv; the gel threshold delta_c amplifies the
    chemistry's relative error near the onset of expansion), 1e-5 by 2.3e-4 (23 x 1e-5).
    The factor 4: two runs each within its solver error of the exact path differ by up to
    twice that error, and a further 2 for rows and platforms not measured.
  - cracked_facet_fraction: 4 (5 dyn/1e-5 + 1 cv/1e-6) = 24 facets of the mesh's total
    (16692): the facets within the equilibrium error of their tensile limit can go either way;
    measured 4 and 5 facets for dynamic_rtol 1e-6 and 1e-7, 1 for cvode_rtol 1e-5 and 1e-7.
  - chemistry reaction_degree, imbibed_water_kg_m3: rtol 100 cv, atol 1e-8, as in
    test_coupled_gold.py (CVODE's global error is a few rtol; measured 4.9 cv against
    cvode_rtol 1e-7).
  - t_days, T_C, rh: exact.
These are below any change of the physics: a 2 % change of asr.water_capacity_kg_m3 moves
the expansions by 5-36 % and the cracked facets by up to 380; of material.sigma_t_MPa by
0.5-0.7 % (more than 10 times the tolerance) and up to 116 facets (check by hand:
LASR_GOLD_SET=material.sigma_t_MPa=4.1106 must fail, tests/regress/README.md).  Halving
coupling.max_eigenstrain_increment moves them by up to 7.4e-4: a changed coupling step rule
is a changed answer, which needs a regenerated gold and a commit saying why.
Also, tied to the same tolerances: every row's static_residual_ratio <= dyn (the acceptance
criterion), kinetic_energy_ratio <= solver.quasi_static_tol (1e-4), summary quasi_static;
the mesh (particles, aggregates, facets, tets) equals the gold's exactly; the gold cracks
(final cracked fraction >= 0.3, so a regenerated gold still tests the cracking law).
Determinism: a second run of the same scene to day 140 (cracking under way) reproduces the
first 140 days byte for byte (series.csv without wall_s).
About 11 s of CPU (the 200-day run and the 140-day one).
"""
import os
import re
import shutil
import sys

sys.dont_write_bytecode = True     # no __pycache__ in the source tree

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
sys.path.insert(0, os.path.dirname(__file__))
import goldlib  # noqa: E402
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary  # noqa: E402

NAME = "coupled_small_ldpm"
SCENE = os.path.join(SRC, "tests/regress/data/%s.yaml" % NAME)
GOLD_CSV = goldlib.gold_path(NAME + ".csv")
GOLD_JSON = goldlib.gold_path(NAME + ".json")
DROP = ("wall_s",)
MESH_KEYS = ("n_particles", "n_aggregates", "n_facets", "n_tets")
QUASI_STATIC_TOL = 1e-4     # solver.quasi_static_tol, its default (not set in the scene)
K_SAFE = 4                  # two results each within its own error (2), margin 2
EPS_PER_DYN, EPS_PER_CV = 10.0, 25.0          # expansion error per unit rtol (measured)
FACETS_PER_DYN, FACETS_PER_CV = 5 / 1e-5, 1 / 1e-6   # cracked facets per unit rtol (measured)


def scene_rtols(path=SCENE):
    text = open(path).read()
    get = lambda key: float(re.search(r"^\s*%s:\s*(\S+)" % key, text, re.M).group(1))
    return get("dynamic_rtol"), get("cvode_rtol")


def tolerances(dyn, cv):
    return {"eps_rtol": K_SAFE * (EPS_PER_DYN * dyn + EPS_PER_CV * cv), "eps_atol": 1e-10,
            "chem_rtol": 100 * cv, "chem_atol": 1e-8,
            "cracked_facets": K_SAFE * (FACETS_PER_DYN * dyn + FACETS_PER_CV * cv)}


def compare(check, got, got_summary, want, want_json, dyn, cv):
    """The comparison of one run (series dict and summary) with the gold: also used by hand
    on runs with perturbed parameters, which must fail it."""
    tol = tolerances(dyn, cv)
    for key in MESH_KEYS:
        check(got_summary.get(key) == want_json.get(key),
              "%s %s as gold (%s)" % (key, got_summary.get(key), want_json.get(key)))
    n_facets = want_json.get("n_facets") or 1
    for col in ("t_days", "T_C", "rh"):
        goldlib.compare_column(check, got, want, col, 0, 0, label=NAME)
    for col in ("reaction_degree", "imbibed_water_kg_m3"):
        goldlib.compare_column(check, got, want, col, tol["chem_rtol"], tol["chem_atol"], label=NAME)
    for col in ("eps_axial", "eps_lateral", "eps_vol"):
        goldlib.compare_column(check, got, want, col, tol["eps_rtol"], tol["eps_atol"], label=NAME)
    goldlib.compare_column(check, got, want, "cracked_facet_fraction", 0,
                           tol["cracked_facets"] / n_facets, label=NAME)


def main():
    check = Checks()
    fresh_tmp()
    dyn, cv = scene_rtols()
    a, b = (os.path.join(TMP, x) for x in ("a", "b"))
    extra = goldlib.extra_set_args()
    run(["run", SCENE, "-o", a, "--quiet"] + extra, check, a)
    run(["run", SCENE, "-o", b, "--quiet", "--set", "time.end_days=140"] + extra, check, b)
    sa = summary(a)
    if goldlib.UPDATE and sa.get("status") == "ok":
        goldlib.write_csv_without(os.path.join(a, "series.csv"), GOLD_CSV, DROP)
        goldlib.write_json({k: sa[k] for k in MESH_KEYS} | {
            "equilibrium_path": sa["stats"]["equilibrium_path"]}, GOLD_JSON)
        goldlib.write_provenance(NAME, "tests/regress/test_coupled_ldpm_gold.py",
                                 "lasr run tests/regress/data/%s.yaml -o DIR --quiet" % NAME,
                                 [NAME + ".csv", NAME + ".json"])
        print("gold files rewritten:", GOLD_CSV, GOLD_JSON)

    # determinism: the first 140 days again, byte for byte
    la = goldlib.csv_lines_without(os.path.join(a, "series.csv"), DROP)
    lb = goldlib.csv_lines_without(os.path.join(b, "series.csv"), DROP)
    check(len(lb) == 9 and lb == la[:len(lb)],
          "a second run to day 140 repeats the first 140 days byte for byte (%d rows)" % len(lb))

    # the run is what the gold stands for, and its equilibria meet the solver tolerance
    got = series(a)
    st = sa.get("stats", {})
    check(st.get("equilibrium_path") == "stiffness_relaxation",
          "equilibrium path stiffness_relaxation (%s)" % st.get("equilibrium_path"))
    check(st.get("quasi_static") is True, "summary stats.quasi_static")
    check(all(0 <= r <= dyn for r in got.get("static_residual_ratio", [-1])),
          "every row's static_residual_ratio <= dynamic_rtol %g (max %g)"
          % (dyn, max(got.get("static_residual_ratio", [-1]))))
    check(all(0 <= r <= QUASI_STATIC_TOL for r in got.get("kinetic_energy_ratio", [-1])),
          "every row's kinetic_energy_ratio <= quasi_static_tol %g (max %g)"
          % (QUASI_STATIC_TOL, max(got.get("kinetic_energy_ratio", [-1]))))

    have_gold = os.path.exists(GOLD_CSV) and os.path.exists(GOLD_JSON)
    if not check(have_gold, "gold files exist: %s, %s" % (GOLD_CSV, GOLD_JSON)):
        check.finish()
    want, want_json = series(GOLD_CSV), goldlib.read_json(GOLD_JSON)
    check(want["cracked_facet_fraction"][-1] >= 0.3,
          "the gold cracks: final cracked fraction %g >= 0.3" % want["cracked_facet_fraction"][-1])
    check(want_json.get("equilibrium_path") == "stiffness_relaxation", "gold on stiffness_relaxation")
    compare(check, got, sa, want, want_json, dyn, cv)
    check.finish()


if __name__ == "__main__":
    main()
