"""test_mech_tension_gold.py — regression of the direct tension test scene with the LDPM
cracking law (tests/regress/data/tension_prism.yaml, a copy of scenarios/tension_prism_ldpm.yaml:
40 x 40 x 80 mm, glued platens, through the peak until the load has fallen to half of it)
against its gold: gold/tension_prism.csv (the load-strain curve, series.csv without wall_s and
the newton_iterations counter) and gold/tension_prism.json (summary.json's test block: peak
load, strength, peak strain, apparent modulus, end reason, steps; mesh counts);
gold/tension_prism.provenance says which commit and build wrote them.  Update mode:
LASR_UPDATE_GOLD=1 (tests/regress/regen_gold.sh).

Tolerances are multiples of the scene's solver.dynamic_rtol = dyn (1e-5: an equilibrium is
accepted once its static residual and momentum are below dyn of the force scale; the scene has
no chemistry and a fixed displacement step, so the equilibrium is the only solver tolerance).
The multiples are the gold's own solver error, measured as its distance from runs at
dynamic_rtol 1e-6, 1e-7 (and 3e-5) on this scene (commit 6861096), times 4 (two runs each
within its error differ by up to twice it; 2 for rows and platforms not measured):
  - rows up to the peak (ascending branch; elastic rows are exact, the elastic predictor
    solves them in one step): load_N, axial_stress_MPa, lateral_strain rtol 4 x 20 dyn = 8e-4
    (measured <= 2e-4); cracked facets within 4 x 1 = 4 facets (measured <= 1), also the
    peak load and strength;
  - rows after the peak (softening under displacement control, where which facets open
    first is decided by the equilibrium error): rtol 4 x 600 dyn = 2.4e-2 (measured 6e-3 at
    dynamic_rtol 1e-7, 2e-2 at 3e-5); cracked facets within 4 x 5 = 20 (measured <= 5; 8
    at 3e-5);
  - step, displacement_mm, axial_strain: imposed, exact (rtol 1e-12); test.peak_strain within
    one strain step (the peak is a sampled row); test.E_apparent_MPa rtol 1e-6 (elastic: one
    linear solve, dynamic_rtol does not move it); end_reason, steps and mesh counts exact.
A 2 % change of material.sigma_t_MPa moves the cracking ascending loads by 0.7-2 % (9-25 times
the tolerance), the softening rows by 10-20 %, the peak by 2 %, and adds a step; 0.5 % still
moves the ascending loads by up to 5e-3 (LASR_GOLD_SET=material.sigma_t_MPa=4.1106 must fail,
tests/regress/README.md).  Also: max_static_residual_ratio <= dyn, quasi_static, path
stiffness_relaxation; a second run repeats the series byte for byte.  About 1 s of CPU.
"""
import os
import sys

sys.dont_write_bytecode = True     # no __pycache__ in the source tree

sys.path.insert(0, os.path.dirname(__file__))
import mechgold  # noqa: E402

SPEC = {"pre": {"curve": 20.0, "facets": 1 / 1e-5},
        "post": {"curve": 600.0, "facets": 5 / 1e-5},
        "E_rtol": 1e-6}

if __name__ == "__main__":
    mechgold.main("tension_prism", "tests/regress/test_mech_tension_gold.py", SPEC)
