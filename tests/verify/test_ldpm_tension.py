"""test_ldpm_tension.py — direct tension of a prism with the LDPM cracking law under
displacement control (scenarios/tension_prism_ldpm.yaml: 40 x 40 x 80 mm, d 6-10 mm, glued
platens, Cusatis 2011 part2, facet tensile strength sigma_t = 4.03 MPa).

1. The load passes a peak inside the series (not at its first or last step) and the test
   stops in the softening branch with the load at or below half of the peak
   (test.stop_fraction 0.5); cracking grows from 0 before the first facet reaches its
   strength to > 0 at the end; the load never changes sign.
2. Strength band 0.5 sigma_t <= f_t <= 1.1 sigma_t.  Origin: lower end — in uniaxial
   tension a facet normal to the axis carries sigma_N = E0 eps = (E0/E) sigma, so the first
   facets reach sigma_t at sigma = (E/E0) sigma_t, about 0.66 sigma_t for alpha = 0.25
   (elastic affine estimate E/E0 = (2 + 3 alpha)/(4 + alpha) = 0.647); cracking must start
   there (within the mesh's stress scatter, taken as 25 %) and the peak comes after it.
   Upper end — the final crack transmits at most sigma_t on the projected areas of its
   facets, whose sum over a section is the section's area for a plane crack; 10 % is
   allowed for a tortuous crack and the shear strength of inclined facets.
3. The initial modulus (test.E_apparent_MPa after 2 elastic steps) equals the elastic
   law's modulus on the same mesh and platens (elastic.E_apparent_MPa of a one-step
   elastic run, the Cusatis law being linear with the same E0, alpha below its strength),
   within 1e-6 relative (the Newton residual tolerance 1e-8 times the conditioning).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "scenarios/tension_prism_ldpm.yaml")
out = os.path.join(TMP, "tension")
rc, err = run(["run", scene, "-o", out, "--quiet"], check, "tension test")
if rc == 0:
    s, sm = series(out), summary(out)
    t = sm["test"]
    load = s["load_N"]
    k = max(range(len(load)), key=lambda i: load[i])
    check(0 < k < len(load) - 1, "peak inside the series (step %d of %d)" % (k, len(load) - 1))
    check(t["end_reason"] == "softened", "stopped in the softening branch (%s)" % t["end_reason"])
    check(abs(t["peak_load_N"] - load[k]) <= 1e-9 * load[k], "summary peak = series peak")
    check(load[-1] <= 0.5 * load[k], "final load %.4g <= half the peak %.4g" % (load[-1], load[k]))
    check(all(v >= 0 for v in load), "tension throughout")
    check(s["cracked_facet_fraction"][1] == 0 and s["cracked_facet_fraction"][-1] > 0, "cracks grow from none")
    sig_t = 4.03  # part2 (Cusatis et al. 2011 Part II)
    ft = t["strength_MPa"]
    check(abs(ft - load[k] / 1600.0) < 1e-9 * ft, "strength = peak / 40x40 mm2")
    check(0.5 * sig_t <= ft <= 1.1 * sig_t, "f_t = %.3f MPa within [0.5, 1.1] sigma_t" % ft)
    el = os.path.join(TMP, "elastic")
    rc2, _ = run(["run", scene, "-o", el, "--quiet", "--set", "physics.mechanics=elastic",
                  "--set", "loading.axial_strain=2e-5"], check, "elastic run")
    if rc2 == 0:
        E_el = summary(el)["elastic"]["E_apparent_MPa"]
        E = t["E_apparent_MPa"]
        check(abs(E - E_el) <= 1e-6 * E_el, "initial modulus %.6g = elastic %.6g" % (E, E_el))
check.finish()
