"""mechgold.py — the gold-file regression of a mechanical test scene (lasr run of a scene with
test.kind tension/compression): series.csv (the load-strain curve) and summary.json's test
block against gold/<name>.csv and gold/<name>.json.  The tolerances are given by the calling
test (test_mech_tension_gold.py, test_mech_compression_gold.py) as multiples of the scene's
solver.dynamic_rtol; their banners say where the multiples come from.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
sys.path.insert(0, os.path.dirname(__file__))
import goldlib  # noqa: E402
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary  # noqa: E402

DROP = ("wall_s", "newton_iterations")      # a timer and a counter: not regression data
MESH_KEYS = ("n_particles", "n_facets", "n_tets")
QUASI_STATIC_TOL = 1e-4                     # solver.quasi_static_tol, its default
K_SAFE = 4                                  # two results each within its own error (2), margin 2


def scene_dynamic_rtol(path):
    return float(re.search(r"^\s*dynamic_rtol:\s*(\S+)", open(path).read(), re.M).group(1))


def scene_strain_step(path):
    return float(re.search(r"^\s*strain_step:\s*(\S+)", open(path).read(), re.M).group(1))


def tiers(want, pre, post):
    """Rows up to and including the gold's peak (largest |load|) get the tolerances `pre`,
    the rows after it `post`."""
    load = [abs(x) for x in want["load_N"]]
    ipk = load.index(max(load))
    return [(list(range(ipk + 1)), pre), (list(range(ipk + 1, len(load))), post)]


def compare(check, name, got, got_summary, want, want_json, dyn, strain_step, spec):
    """spec: 'pre' and 'post' dicts of {'curve': error per unit dynamic_rtol of the load,
    stress and lateral strain, 'facets': cracked facets per unit dynamic_rtol}, and
    'E_rtol'.  Tolerance = K_SAFE x measured factor x dyn."""
    for key in MESH_KEYS:
        check(got_summary.get(key) == want_json.get(key),
              "%s %s as gold (%s)" % (key, got_summary.get(key), want_json.get(key)))
    n_facets = want_json.get("n_facets") or 1
    goldlib.compare_column(check, got, want, "step", 0, 0, label=name)
    for col in ("displacement_mm", "axial_strain"):        # imposed: exact up to round-off
        goldlib.compare_column(check, got, want, col, 1e-12, 1e-15, label=name)
    if "load_N" not in want or "load_N" not in got:
        check(False, "%s: load_N in run and gold" % name)
        return
    for rows, t in tiers(want, spec["pre"], spec["post"]):
        if not rows:
            continue
        part = "%s rows %d-%d" % (name, rows[0], rows[-1])
        rt = K_SAFE * t["curve"] * dyn
        goldlib.compare_column(check, got, want, "load_N", rt, 1e-6, rows, part)
        goldlib.compare_column(check, got, want, "axial_stress_MPa", rt, 1e-9, rows, part)
        goldlib.compare_column(check, got, want, "lateral_strain", rt, 1e-12, rows, part)
        goldlib.compare_column(check, got, want, "cracked_facet_fraction", 0,
                               K_SAFE * t["facets"] * dyn / n_facets, rows, part)
    gt, wt = got_summary.get("test", {}), want_json.get("test", {})
    rt_peak = K_SAFE * spec["pre"]["curve"] * dyn
    for key, rt in (("peak_load_N", rt_peak), ("strength_MPa", rt_peak)):
        g, w = gt.get(key), wt.get(key)
        check(g is not None and w is not None and abs(g - w) <= rt * abs(w),
              "test.%s %s within rtol %.3g of gold %s" % (key, g, rt, w))
    ekey = "E_MPa" if "E_MPa" in wt else "E_apparent_MPa"
    g, w = gt.get(ekey), wt.get(ekey)
    check(g is not None and w is not None and abs(g - w) <= spec["E_rtol"] * abs(w),
          "test.%s %s within rtol %g of gold %s" % (ekey, g, spec["E_rtol"], w))
    g, w = gt.get("peak_strain"), wt.get("peak_strain")
    check(g is not None and w is not None and abs(g - w) <= 1.0001 * strain_step,
          "test.peak_strain %s within one strain step (%g) of gold %s" % (g, strain_step, w))
    for key in ("kind", "end_reason", "steps"):
        check(gt.get(key) == wt.get(key), "test.%s %s as gold (%s)" % (key, gt.get(key), wt.get(key)))


def main(name, test_file, spec, prefix_set=None, prefix_rows=None):
    """Run the scene tests/regress/data/<name>.yaml (twice: the second run in full, or with
    prefix_set overrides that end it after prefix_rows rows (step 0 included), must repeat
    the first byte for byte) and compare it with its gold; update mode rewrites the gold."""
    check = Checks()
    fresh_tmp()
    scene = os.path.join(SRC, "tests/regress/data/%s.yaml" % name)
    gold_csv, gold_json = goldlib.gold_path(name + ".csv"), goldlib.gold_path(name + ".json")
    dyn, strain_step = scene_dynamic_rtol(scene), scene_strain_step(scene)
    a, b = (os.path.join(TMP, x) for x in ("a", "b"))
    extra = goldlib.extra_set_args()
    run(["run", scene, "-o", a, "--quiet"] + extra, check, a)
    pre = []
    for kv in prefix_set or []:
        pre += ["--set", kv]
    run(["run", scene, "-o", b, "--quiet"] + pre + extra, check, b)
    sa = summary(a)
    if goldlib.UPDATE and sa.get("status") == "ok":
        goldlib.write_csv_without(os.path.join(a, "series.csv"), gold_csv, DROP)
        goldlib.write_json({k: sa[k] for k in MESH_KEYS} | {
            "test": {k: v for k, v in sa["test"].items() if k != "history_bytes"},  # a size
            "equilibrium_path": sa["stats"]["equilibrium_path"]}, gold_json)
        goldlib.write_provenance(name, test_file,
                                 "lasr run tests/regress/data/%s.yaml -o DIR --quiet" % name,
                                 [name + ".csv", name + ".json"])
        print("gold files rewritten:", gold_csv, gold_json)

    la = goldlib.csv_lines_without(os.path.join(a, "series.csv"), DROP)
    lb = goldlib.csv_lines_without(os.path.join(b, "series.csv"), DROP)
    n = prefix_rows + 1 if prefix_rows else len(la)
    check(len(lb) == n and lb == la[:n],
          "the second run repeats the first %d rows byte for byte (got %d rows)" % (n - 1, len(lb) - 1))

    got, st = series(a), sa.get("stats", {})
    check(st.get("equilibrium_path") == "stiffness_relaxation",
          "equilibrium path stiffness_relaxation (%s)" % st.get("equilibrium_path"))
    check(st.get("quasi_static") is True, "summary stats.quasi_static")
    r = st.get("max_static_residual_ratio", -1)
    check(0 <= r <= dyn, "max_static_residual_ratio %g <= dynamic_rtol %g" % (r, dyn))
    k = st.get("max_kinetic_energy_ratio", -1)
    check(0 <= k <= QUASI_STATIC_TOL, "max_kinetic_energy_ratio %g <= %g" % (k, QUASI_STATIC_TOL))

    if not check(os.path.exists(gold_csv) and os.path.exists(gold_json),
                 "gold files exist: %s, %s" % (gold_csv, gold_json)):
        check.finish()
    want, want_json = series(gold_csv), goldlib.read_json(gold_json)
    load = [abs(x) for x in want["load_N"]]
    check(load.index(max(load)) < len(load) - 1 and load[-1] < max(load),
          "the gold passes its peak (the descending branch is in it)")
    compare(check, name, got, sa, want, want_json, dyn, strain_step, spec)
    check.finish()
