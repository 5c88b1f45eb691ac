"""test_ldpm_descending_branch.py — verification.md item 30: the mechanical test scenes on the
default pseudo-dynamic equilibrium path (solver.equilibrium: auto = stiffness_relaxation
with the cracking law) follow the softening branch under platen displacement control.

1. Compression (scenarios/compression_cube_ldpm.yaml, 50 mm cube, sliding platens, strain
   steps 1e-4, test.stop_fraction 0.5): exit 0, end_reason "softened" with the last load at
   most half the peak, and every state in between converged: the series has states after
   the peak at loads between 0.9 and 0.5 of it (the descending branch, which the static
   Newton path cannot enter: it stalls at 19.7 MPa, BENCHMARKS.md), and summary.json says
   stats.quasi_static true.  The strength lies within 3 % of the refactorizing static retry
   driver's 27.5-27.8 MPa (the issue's bound: [0.97 x 27.5, 1.03 x 27.8] MPa; measured 27.6).
2. Tension (scenarios/tension_prism_ldpm.yaml, glued platens, softening to half the peak):
   the peak load on the pseudo-dynamic path is within 1 % of the static path's on the same
   scene (the issue's bound; measured 0.08 %), both end "softened".
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import LASR, Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
tension = os.path.join(SRC, "scenarios/tension_prism_ldpm.yaml")
t_static, t_dyn = os.path.join(TMP, "t_static"), os.path.join(TMP, "t_dyn")
p_s = subprocess.Popen([LASR, "run", tension, "-o", t_static, "--quiet", "--set", "solver.equilibrium=static"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
p_d = subprocess.Popen([LASR, "run", tension, "-o", t_dyn, "--quiet"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
comp = os.path.join(TMP, "compression")
rc, err = run(["run", os.path.join(SRC, "scenarios/compression_cube_ldpm.yaml"), "-o", comp, "--quiet"], check,
              "compression cube")
if rc == 0:
    sm, s = summary(comp), series(comp)
    t = sm["test"]
    print("compression: strength %.4g MPa at %.3g, end %s at %.3g of the peak, %d steps"
          % (t["strength_MPa"], t["peak_strain"], t["end_reason"], t["final_load_fraction"], t["steps"]))
    check(sm["stats"].get("equilibrium_path") == "stiffness_relaxation", "pseudo-dynamic path by default")
    check(t["end_reason"] == "softened" and t["final_load_fraction"] <= 0.5,
          "down to half the peak (%s, %.3g)" % (t["end_reason"], t["final_load_fraction"]))
    loads = [abs(v) for v in s["load_N"]]
    k_peak = max(range(len(loads)), key=lambda i: loads[i])
    branch = [v / loads[k_peak] for v in loads[k_peak + 1:]]
    check(any(0.5 < f < 0.9 for f in branch) and len(branch) >= 3,
          "states on the descending branch (%s)" % ", ".join("%.2f" % f for f in branch))
    check(abs(t["peak_load_N"] - loads[k_peak]) < 1e-9 * loads[k_peak], "peak of the series = summary")
    check(0.97 * 27.5 <= t["strength_MPa"] <= 1.03 * 27.8,
          "strength %.4g MPa within 3 %% of 27.5-27.8 MPa" % t["strength_MPa"])
    check(sm["stats"].get("quasi_static") is True, "every state quasi-static")
_, e_s = p_s.communicate()
_, e_d = p_d.communicate()
check(p_s.returncode == 0 and p_d.returncode == 0, "tension runs: %d %s / %d %s"
      % (p_s.returncode, e_s.strip(), p_d.returncode, e_d.strip()))
if p_s.returncode == 0 and p_d.returncode == 0:
    a, b = summary(t_static)["test"], summary(t_dyn)["test"]
    rel = abs(b["peak_load_N"] - a["peak_load_N"]) / a["peak_load_N"]
    print("tension peak: static %.6g N, pseudo-dynamic %.6g N (%.3g)" % (a["peak_load_N"], b["peak_load_N"], rel))
    check(rel <= 0.01, "tension peaks within 1 %% (%.3g)" % rel)
    check(a["end_reason"] == "softened" and b["end_reason"] == "softened", "both soften to the stop fraction")
check.finish()
