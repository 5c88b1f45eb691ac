"""test_post_expansion_item28.py — (about 15 CPU s; ~20 s wall on 2 cores, ~3x under ASan)
verification.md item 28: after ASR expansion the elastic
modulus drops more, in relative terms, than the compressive strength.

A coupled ASR run with the LDPM cracking law (tests/verify/data/post_expansion_cube.yaml:
50 mm cube, d 6-10 mm, 38 degC, free expansion to day 140, about 20 % of the facets cracked)
on the mesostructure of scenarios/compression_cube_ldpm.yaml; then that compression scene
twice: on the virgin specimen, and from the run's final state (initial_state.from_run: its
checkpoint.h5 gives the displacements, the facet history and the eigenstrains, which stay
fixed).  E is the modulus of the first 1e-4 strain step (test.E_MPa), f_c the peak of the
load path (the default pseudo-dynamic path follows it into the descending branch; the two
runs use the same stepping).
1. The post-expansion test reads the state: test.initial_state_t_days = 140 and its
   initial cracked fraction equals the ASR run's final one (same facets, same threshold).
2. E_after < E_before: cracks lower the stiffness.
3. The relative drop of E exceeds that of f_c: (E_b - E_a)/E_b > (fc_b - fc_a)/fc_b
   (Swamy & Al-Asali 1988, and the item: stiffness is the most sensitive property).
4. A state from another mesostructure is refused with exit code 2 (naming the key).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import LASR, Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
asr = os.path.join(TMP, "asr")
cube = os.path.join(SRC, "scenarios/compression_cube_ldpm.yaml")
steps = ["--quiet", "--set", "test.max_cuts=2"]
before = os.path.join(TMP, "before")
p_b = subprocess.Popen([LASR, "run", cube, "-o", before] + steps, stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
rc, _ = run(["run", os.path.join(SRC, "tests/verify/data/post_expansion_cube.yaml"), "-o", asr, "--quiet"],
            check, "ASR run")
_, err_b = p_b.communicate()
check(p_b.returncode == 0, "virgin compression: exit code %d: %s" % (p_b.returncode, err_b.strip()))
if rc == 0 and p_b.returncode == 0:
    after = os.path.join(TMP, "after")
    rc2, err2 = run(["run", cube, "-o", after, "--set", "initial_state.from_run=" + asr] + steps)
    # exit 3: the equilibrium was lost at the smallest step before the instability rule applied;
    # the summary then holds the converged path's peak as well (a lower bound, like the rule's)
    check(rc2 in (0, 3) and summary(after)["test"]["steps"] >= 3, "post-expansion compression: %d %s" % (rc2, err2))
    if rc2 in (0, 3):
        b, a = summary(before)["test"], summary(after)["test"]
        crack_asr = series(asr)["cracked_facet_fraction"][-1]
        check(abs(a["initial_state_t_days"] - 140) < 1e-9, "state of day 140 read")
        check(crack_asr > 0 and abs(a["initial_cracked_facet_fraction"] - crack_asr) < 1e-12,
              "the ASR cracks are there (%.4g = %.4g)" % (a["initial_cracked_facet_fraction"], crack_asr))
        dE = (b["E_MPa"] - a["E_MPa"]) / b["E_MPa"]
        dfc = (b["strength_MPa"] - a["strength_MPa"]) / b["strength_MPa"]
        print("E %.5g -> %.5g MPa (drop %.3f), f_c %.4g -> %.4g MPa (drop %.3f)"
              % (b["E_MPa"], a["E_MPa"], dE, b["strength_MPa"], a["strength_MPa"], dfc))
        check(dE > 0, "stiffness drops after expansion")
        check(dE > dfc, "E drops more than f_c (%.3f > %.3f)" % (dE, dfc))
    # another mesostructure: refused before anything is computed
    rc3, err3 = run(["run", cube, "-o", os.path.join(TMP, "other"), "--quiet", "--set", "mesostructure.seed=2",
                     "--set", "initial_state.from_run=" + asr])
    check(rc3 == 2 and "initial_state.from_run" in err3, "another mesh refused (exit %d: %s)" % (rc3, err3.strip()))
check.finish()
