"""test_ldpm_compression_retry.py — (about 8 CPU s) the compression cube's "instability" at
-8e-4 is a stall of the BFGS Newton driver, not a limit point of the equilibrium path:
test.retry_refactor_every (src/couple/run_mech_test.c) passes it.

scenarios/compression_cube_ldpm.yaml on the static path (solver.equilibrium: static) with
strain steps of 2e-4 up to 1.2e-3, twice:
A without the retry (the scene as it is), B with test.retry_refactor_every=1 (a failed
equilibrium solved again by a driver that factorizes the law's secant every iteration).
1. A ends at "instability" before 1.2e-3 (the stall this option is for; if A stopped failing
   here, the test would no longer show that B's retry matters).
2. B reaches test.max_strain (end_reason "max_strain") with at least one retried equilibrium
   converged (stats.retry_converged), none failing at the smallest step.
3. B takes A's steps exactly until A's first failure: the retry only acts on a failed
   equilibrium, so the rows A converged before its first cut are the same numbers
   (relative 1e-12: the same operations).
4. B's path is an equilibrium path of the same specimen beyond A's end: its load keeps
   growing with the platen displacement (pre-peak, each step's |F| larger than the last) and
   its lateral strain too, and its last load exceeds A's peak by more than 10 %
   (measured: 25.1 MPa against 19.1).  If A's end were a true limit point (snap-back), no
   equilibrium with a larger load would exist at the next displacement.
5. A negative test.retry_refactor_every is refused with exit code 2 naming the key.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import LASR, Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "scenarios/compression_cube_ldpm.yaml")
common = ["--quiet", "--set", "solver.equilibrium=static", "--set", "test.strain_step=2e-4",
          "--set", "test.max_strain=1.2e-3"]
a_dir, b_dir = os.path.join(TMP, "a"), os.path.join(TMP, "b")
p_a = subprocess.Popen([LASR, "run", scene, "-o", a_dir] + common, stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
rc_b, err_b = run(["run", scene, "-o", b_dir, "--set", "test.retry_refactor_every=1"] + common, check,
                  "compression with retry")
_, err_a = p_a.communicate()
check(p_a.returncode == 0, "compression without retry: exit code %d: %s" % (p_a.returncode, err_a.strip()))
if rc_b == 0 and p_a.returncode == 0:
    ta, tb = summary(a_dir)["test"], summary(b_dir)
    sa, sb = series(a_dir), series(b_dir)
    st = tb["stats"]
    tb = tb["test"]
    print("A: %s at %.4g MPa after %d steps; B: %s at %.4g MPa, %d retries (%d converged)"
          % (ta["end_reason"], ta["strength_MPa"], ta["steps"], tb["end_reason"], tb["strength_MPa"],
             st["retry_equilibria"], st["retry_converged"]))
    check(ta["end_reason"] == "instability", "A stalls before 1.2e-3 (%s)" % ta["end_reason"])
    check(tb["end_reason"] == "max_strain", "B reaches 1.2e-3 (%s)" % tb["end_reason"])
    check(st["retry_converged"] >= 1, "B converged %d retried equilibria" % st["retry_converged"])
    # A's rows before its first cut: nominal steps, delta_i = -i h (h = 2e-4 x 50 mm)
    h = 2e-4 * ta["height_mm"]
    n = 0
    while n < len(sa["step"]) and abs(sa["displacement_mm"][n] + n * h) <= 1e-9 * h:
        n += 1
    same = all(abs(sa[k][i] - sb[k][i]) <= 1e-12 * max(1.0, abs(sa[k][i]))
               for k in ("displacement_mm", "load_N", "lateral_strain") for i in range(min(n, len(sb["step"]))))
    check(n >= 2 and len(sb["load_N"]) > n and same, "B repeats A's %d rows before A's first cut" % n)
    load = [-v for v in sb["load_N"]]
    lat = sb["lateral_strain"]
    check(all(load[i + 1] > load[i] for i in range(len(load) - 1)), "B's load grows at every step")
    check(all(lat[i + 1] > lat[i] for i in range(len(lat) - 1)), "B's lateral strain grows at every step")
    check(load[-1] > 1.1 * ta["peak_load_N"], "B's last load %.6g N > 1.1 x A's peak %.6g N"
          % (load[-1], ta["peak_load_N"]))
rc3, err3 = run(["run", scene, "-o", os.path.join(TMP, "bad"), "--quiet", "--set", "test.retry_refactor_every=-1"])
check(rc3 == 2 and "test.retry_refactor_every" in err3, "negative retry refused (exit %d: %s)" % (rc3, err3.strip()))
check.finish()
