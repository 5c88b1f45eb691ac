"""test_ldpm_compression.py — unconfined compression of a cube with the LDPM cracking law
under displacement control (scenarios/compression_cube_ldpm.yaml: 50 mm cube, d 6-10 mm,
sliding platens, Cusatis 2011 part2), against the tension scene's strength.

1. The test ends normally: past its linear range the small cube loses equilibrium at a
   limit point (lateral splitting; end_reason "instability") or softens below 80 % of the
   peak; the load is compressive throughout and grows to its peak; facets crack (lateral
   splitting) before the end.
2. Compressive strength >> tensile strength: 5 <= f_c/f_t <= 15.  Origin: for concrete the
   direct tensile strength is commonly quoted as roughly 1/7 to 1/12 of the compressive
   strength (e.g. Neville, Properties of Concrete), and frictionless platens lower the
   measured f_c against rigid frictional platens (van Mier's low-friction tests), taken here
   as up to 30 %: 0.7 x 7 ~ 5 to 12 x 1.25 = 15.  A loose band: the small cube ends at a
   limit point (the converged path's peak, see BENCHMARKS.md), measured 5.4.
   f_t is the strength of tests/verify/test_ldpm_tension.py's scene (same mix and law).
3. The initial modulus (test.E_MPa after one step, elastic) equals the elastic law's
   uniaxial modulus on the same mesh and sliding platens within 1e-6 relative (same
   reasoning as the tension test).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import LASR, Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "scenarios/compression_cube_ldpm.yaml")
out = os.path.join(TMP, "compression")
tens = os.path.join(TMP, "tension")
# the tension scene runs alongside (wall time of the test)
p_t = subprocess.Popen([LASR, "run", os.path.join(SRC, "scenarios/tension_prism_ldpm.yaml"), "-o", tens, "--quiet"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
rc, err = run(["run", scene, "-o", out, "--quiet", "--set", "test.max_cuts=2"],
              check, "compression test")
_, err_t = p_t.communicate()
check(p_t.returncode == 0, "tension test: exit code %d: %s" % (p_t.returncode, err_t.strip()))
if rc == 0:
    s, sm = series(out), summary(out)
    t = sm["test"]
    load = [-v for v in s["load_N"]]
    check(t["end_reason"] in ("instability", "softened"), "ended at the peak (%s)" % t["end_reason"])
    check(all(v >= 0 for v in load), "compression throughout")
    check(abs(t["peak_load_N"] - max(load)) <= 1e-9 * max(load), "summary peak = series peak")
    check(load[1] < 0.5 * max(load), "the load grows to its peak")
    print("f_c %.4g MPa, end %s, %d steps" % (t["strength_MPa"], t["end_reason"], t["steps"]))
    check(s["cracked_facet_fraction"][-1] > 0, "cracked at the end")
    fc = t["strength_MPa"]
    if p_t.returncode == 0:
        ft = summary(tens)["test"]["strength_MPa"]
        check(5 <= fc / ft <= 15, "f_c/f_t = %.3g / %.3g = %.3g within [5, 15]" % (fc, ft, fc / ft))
    el = os.path.join(TMP, "elastic")
    rc3, _ = run(["run", scene, "-o", el, "--quiet", "--set", "physics.mechanics=elastic",
                  "--set", "loading.axial_strain=-1e-4"], check, "elastic run")
    if rc3 == 0:
        E_el = summary(el)["elastic"]["E_MPa"]
        print("E %.6g MPa, elastic %.6g MPa" % (t["E_MPa"], E_el))
        check(abs(t["E_MPa"] - E_el) <= 1e-6 * E_el, "initial modulus %.6g = elastic %.6g" % (t["E_MPa"], E_el))
check.finish()
