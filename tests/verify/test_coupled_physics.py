"""test_coupled_physics.py — the coupled ASR loop (lasr run, elastic facets + chemistry).

1. Verification item 10 through the whole coupled path: no gel (alkali 0, below the
   threshold) and a uniform imposed eigenstrain e (acting from the first step on, like
   the gel): the free specimen's measured strains are 0 at t = 0 and then e (axial,
   lateral) and 3e (volumetric) in every row, and every facet traction
   vanishes (tolerance: solver residual, 1e-8 relative to E0 e).
2. Monotone physics: more alkali, or a higher temperature, never expands less
   (final volumetric expansion strictly increasing over three values each).
3. A sustained axial stress: expansion is measured from the loaded state at t = 0 (the
   elastic shortening is not ASR expansion), so eps_axial = 0 at t = 0.  With the elastic
   facet law the response is linear, so the ASR expansion under load superposes: it equals
   the free expansion up to the restraint of the flat bottom platen (within 5 %).  (The
   reduction of axial expansion under load, item 27, needs cracking: the full facet law.)
4. The XDMF time series (result.xdmf: particles, result_facets.xdmf: facets) loads with
   meshio's TimeSeriesReader with one step per output row and the named fields.
6. Passive restraint by a steel ring (thickness t, modulus E_s) around a cylinder with no gel
   and a uniform imposed eigenstrain e: a long elastic cylinder under the ring pressure
   p = (E_s t/R^2) u_r has eps_r = e / (1 + (1 - nu) E_s t / (R E)) and
   eps_z = e + 2 nu p / E.  With the LDPM moduli of these meshes, E = 0.63 E0 and
   nu = 0.175 (tests/verify/test_mech_moduli.c measures 0.62-0.645 E0 and 0.171-0.178),
   eps_r within 6 % (the moduli's spread and the discrete springs of the two end
   circles); the axial excess eps_z - e, proportional to nu p / E and so more sensitive,
   within 15 % (measured: about 10 % above the formula on this 80 x 120 mm mesh).
5. Left out what is not needed: a chemistry-only scene reports no mesh or mechanics stage
   in summary.json timings; the coupled scene reports them.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
import meshio
import numpy as np
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")

# 1. imposed uniform eigenstrain, no gel
e = 1e-3
out = os.path.join(TMP, "imposed")
run(["run", scene, "-o", out, "--quiet", "--set", "asr.alkali_kg_m3=0",
     "--set", "loading.imposed_eigenstrain=%g" % e], check, "imposed eigenstrain run")
s = series(out)
check(len(s["t_days"]) == 11, "11 output rows")
for k, want in (("eps_axial", e), ("eps_lateral", e), ("eps_vol", 3 * e)):
    err = max(abs(v - want) for v in s[k][1:])
    check(err < 1e-9 * abs(want) * 1e3, "%s = %g in every row after t = 0 (max error %.3g)" % (k, want, err))
    check(s[k][0] == 0.0, "%s = 0 at t = 0" % k)
with h5py.File(os.path.join(out, "result.h5"), "r") as f:
    steps = sorted(f["steps"].keys())
    tmax = max(np.abs(f["steps"][k]["traction"][...]).max() for k in steps)
    E0 = 43748.0
    check(tmax < 1e-8 * E0 * e, "tractions vanish (max %.3g MPa)" % tmax)
    check(all(f["steps"][k]["traction"].attrs["units"] in (b"MPa", "MPa") for k in steps), "traction units")

# 2. monotone in alkali and temperature
def final_vol(tag, sets):
    o = os.path.join(TMP, tag)
    args = ["run", scene, "-o", o, "--quiet", "--set", "output.fields=false"]
    for kv in sets:
        args += ["--set", kv]
    run(args, check, tag)
    return summary(o)["final"]["eps_vol"]

alk = [final_vol("alk%g" % a, ["asr.alkali_kg_m3=%g" % a]) for a in (4.0, 5.25, 6.5)]
check(alk[0] < alk[1] < alk[2], "more alkali expands more: %s" % alk)
tem = [final_vol("T%g" % T, ["environment.temperature_C=%g" % T]) for T in (30, 38, 45)]
check(tem[0] < tem[1] < tem[2], "higher temperature expands more: %s" % tem)

# 3. sustained axial stress: measured from the loaded state, less axial expansion
out_l = os.path.join(TMP, "loaded")
run(["run", scene, "-o", out_l, "--quiet", "--set", "loading.axial_stress_MPa=10",
     "--set", "output.fields=false"], check, "loaded run")
sl = series(out_l)
sf = series(os.path.join(TMP, "alk5.25"))
check(abs(sl["eps_axial"][0]) < 1e-15 and abs(sl["eps_lateral"][0]) < 1e-15, "zero expansion at t = 0 under load")
check(abs(sl["eps_axial"][-1] - sf["eps_axial"][-1]) < 0.05 * sf["eps_axial"][-1],
      "elastic superposition: axial expansion under 10 MPa (%g) ~ free (%g)" % (sl["eps_axial"][-1], sf["eps_axial"][-1]))
check(abs(sl["eps_vol"][-1] - sf["eps_vol"][-1]) < 0.05 * sf["eps_vol"][-1],
      "elastic superposition: volumetric expansion under 10 MPa (%g) ~ free (%g)" % (sl["eps_vol"][-1], sf["eps_vol"][-1]))

# 4. XDMF time series with meshio
n_rows = len(s["t_days"])
for name, fields in (("result.xdmf", ("displacement", "rotation", "reaction_degree", "water")),
                     ("result_facets.xdmf", ("eigenstrain", "traction"))):
    with meshio.xdmf.TimeSeriesReader(os.path.join(out, name)) as r:
        points, cells = r.read_points_cells()
        check(r.num_steps == n_rows, "%s: %d steps (rows %d)" % (name, r.num_steps, n_rows))
        t, pd, cd = r.read_data(r.num_steps - 1)
        got = set(pd) | set(cd)
        check(set(fields) <= got, "%s fields %s" % (name, sorted(got)))
        check(abs(t - s["t_days"][-1]) < 1e-9, "%s last time %g" % (name, t))
sm = summary(out)
with h5py.File(os.path.join(out, "result.h5"), "r") as f:
    n_shared = len(f["mesh/facets/vertices"])
check(len(points) == n_shared < 3 * sm["n_facets"], "facet grid points = the shared facet vertices")

# 5. what a scene does not need is left out
chem_out = os.path.join(TMP, "chem")
run(["run", os.path.join(SRC, "scenarios/chem_ctp_38C.yaml"), "-o", chem_out, "--quiet",
     "--set", "time.end_days=30"], check, "chemistry-only run")
tc = summary(chem_out)["timings"]
check(not ({"placement", "delaunay", "tessellation", "assembly", "factorization"} & set(tc)),
      "chemistry-only timings have no mesh/mechanics stage: %s" % sorted(tc))
tk = sm["timings"]
check({"placement", "delaunay", "tessellation", "chemistry", "factorization", "solve"} <= set(tk),
      "coupled timings list every stage: %s" % sorted(tk))
check(not os.path.exists(os.path.join(chem_out, "result.h5")), "chemistry-only run writes no result.h5 mesh")

# 6. ring restraint against the closed form
ring = os.path.join(SRC, "tests/regress/data/ring_cylinder.yaml")
E, nu, Es, R, e = 0.63 * 43748.0, 0.175, 200000.0, 40.0, 1e-3
for t in (3.0, 10.0):
    o = os.path.join(TMP, "ring%g" % t)
    run(["run", ring, "-o", o, "--quiet", "--set", "loading.ring_thickness_mm=%g" % t], check, "ring %g mm" % t)
    r = series(o)
    er = e / (1 + (1 - nu) * Es * t / (R * E))
    p = Es * t / R ** 2 * R * er
    ez = e + 2 * nu * p / E
    check(abs(r["eps_lateral"][-1] - er) < 0.06 * er, "ring %g mm: lateral %g ~ %g" % (t, r["eps_lateral"][-1], er))
    check(abs(r["eps_axial"][-1] - ez) < 0.15 * (ez - e),
          "ring %g mm: axial %g ~ %g (excess over e within 15 %%)" % (t, r["eps_axial"][-1], ez))
rc, err = run(["run", scene, "-o", os.path.join(TMP, "ring_prism"), "--quiet", "--set", "loading.ring_thickness_mm=3"])
check(rc == 2 and "needs specimen.shape: cylinder" in err, "a ring on a prism is refused: " + err.strip())
check(not os.path.exists(os.path.join(TMP, "ring_prism")), "refused ring writes nothing")

check.finish()
