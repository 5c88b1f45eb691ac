"""test_mech_compression_gold.py — regression of the unconfined compression test scene with
the LDPM cracking law, shortened to just past the peak (tests/regress/data/
compression_cube_peak.yaml: the 50 mm cube of scenarios/compression_cube_ldpm.yaml, sliding
platens, to 0.18 % strain: the peak, about 27.6 MPa at 0.16 %, and two descending steps; the
full test to half the peak takes about 37 s of CPU, this one about 7 s with its second run) against its gold:
gold/compression_cube_peak.csv (the load-strain curve, series.csv without wall_s and the
newton_iterations counter) and gold/compression_cube_peak.json (summary.json's test block:
peak load, strength, peak strain, modulus, end reason, steps; mesh counts);
gold/compression_cube_peak.provenance says which commit and build wrote them.  Update mode:
LASR_UPDATE_GOLD=1 (tests/regress/regen_gold.sh).

Tolerances are multiples of the scene's solver.dynamic_rtol = dyn (1e-5; no chemistry, a
fixed displacement step: the equilibrium is the only solver tolerance).  The multiples are the
gold's own solver error, measured as its distance from runs at dynamic_rtol 1e-6, 1e-7 (and
3e-5) on this scene (commit 6861096), times 4 (two runs each within its error differ by up to
twice it; 2 for rows and platforms not measured).  Compression cracks the cube diffusely (60 %
of the facets at the peak), so one tolerance serves the whole curve:
  - load_N, axial_stress_MPa, lateral_strain: rtol 4 x 120 dyn = 4.8e-3 (measured: loads
    <= 1.2e-3, the largest at the peak; lateral strains <= 1.3e-3; at dynamic_rtol 3e-5
    2e-3); the peak load and strength likewise;
  - cracked facets within 4 x 15 = 60 facets of 14544 (measured <= 15);
  - step, displacement_mm, axial_strain: imposed, exact (rtol 1e-12); test.peak_strain within
    one strain step; test.E_MPa rtol 1e-6 (elastic: dynamic_rtol does not move it);
    end_reason, steps and mesh counts exact.
A 2 % change of material.sigma_t_MPa moves the loads by up to 4 % (8 times the tolerance),
the peak by 1.9 %, the lateral strains by up to 7 % and the cracked facets by up to 300;
0.5 % still fails (lateral strains at twice the tolerance).  By hand:
LASR_GOLD_SET=material.sigma_t_MPa=4.1106 must fail (tests/regress/README.md).  Also:
max_static_residual_ratio <= dyn, quasi_static, path stiffness_relaxation; a second run to
0.08 % strain repeats the first 8 steps (9 rows) byte for byte.
"""
import os
import sys

sys.dont_write_bytecode = True     # no __pycache__ in the source tree

sys.path.insert(0, os.path.dirname(__file__))
import mechgold  # noqa: E402

SPEC = {"pre": {"curve": 120.0, "facets": 15 / 1e-5},
        "post": {"curve": 120.0, "facets": 15 / 1e-5},
        "E_rtol": 1e-6}

if __name__ == "__main__":
    mechgold.main("compression_cube_peak", "tests/regress/test_mech_compression_gold.py", SPEC,
                  prefix_set=["test.max_strain=8e-4"], prefix_rows=9)
