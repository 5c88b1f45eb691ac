"""test_asr_larive.py — the larive2000 kinetics model (models/asr_larive2000.c) against its
closed forms, proof that a model plugs in through the registry alone.

1. Chemistry only, constant T at 23, 38 and 60 degC: eps_free_est(t) = eps_inf xi(t) with
   Larive's curve xi = (1 - e^{-t/tc}) / (1 + e^{-(t - tl)/tc}) and the Arrhenius times
   tc(T) = tc0 exp(U_C (1/T - 1/T0)), tl likewise with U_L.  CVODE runs at rtol 1e-8, so
   the error is bounded by 1e-6 eps_inf (100 x rtol: the BDF's global error over the
   curve), far below the 1e-3 eps_inf that a wrong activation energy would cost.
2. A temperature history (23 -> 60 degC ramp): the ODE integrated here by classical RK4
   (step 0.01 d, error < 1e-9), the same bound.
3. Identities: reaction_degree = xi, mean_dD_over_D = eps_free_est; no water or gel
   columns (the model computes neither); keys of another model and unknown names are
   exit 2 naming the key.
4. Coupled, elastic law, free expansion: every facet's eigenstrain is eps_inf xi(t) except
   the surface skin's (facets between two boundary nodes do not swell), a fixed pattern
   times xi(t); the elastic lattice is linear, so eps_axial(t) = K eps_inf xi(t) with one
   constant K in (0, 1]: eps_axial(t)/eps_axial(end) = xi(t)/xi(end) up to the
   equilibrium and CVODE tolerances (1e-4 relative).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("LASR_SOURCE_DIR", "."), "tests/common"))
from lasrtest import Checks, SRC, fresh_tmp, run, series  # noqa: E402

EI, TC0, TL0, T0, UC, UL = 0.002, 40.0, 120.0, 311.15, 5400.0, 9400.0


def taus(T_K):
    return (TC0 * math.exp(UC * (1 / T_K - 1 / T0)), TL0 * math.exp(UL * (1 / T_K - 1 / T0)))


def xi_closed(T_K, t):
    tc, tl = taus(T_K)
    return (1 - math.exp(-t / tc)) / (1 + math.exp(-(t - tl) / tc))


def rate(T_K, x):
    tc, tl = taus(T_K)
    a = math.exp(-tl / tc)
    return (1 - x) * (x + a) / (tc * (1 + a))


def xi_rk4(temp_C, t_out, h=0.01):
    """xi at the times t_out for a piecewise-linear temperature table [[t, T_C], ...]."""
    def T_at(t):
        for (t0, v0), (t1, v1) in zip(temp_C, temp_C[1:]):
            if t <= t1:
                return 273.15 + v0 + (v1 - v0) * (max(t, t0) - t0) / (t1 - t0)
        return 273.15 + temp_C[-1][1]
    out, x, t = [], 0.0, 0.0
    for target in t_out:
        while t < target - 1e-12:
            dt = min(h, target - t)
            k1 = rate(T_at(t), x)
            k2 = rate(T_at(t + dt / 2), x + dt / 2 * k1)
            k3 = rate(T_at(t + dt / 2), x + dt / 2 * k2)
            k4 = rate(T_at(t + dt), x + dt * k3)
            x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += dt
        out.append(x)
    return out


check = Checks()
tmp = fresh_tmp()
chem = os.path.join(SRC, "scenarios/chem_ctp_38C.yaml")
common = ["--set", "asr.model=larive2000", "--set", "solver.cvode_rtol=1e-8", "--set", "time.end_days=600",
          "--set", "time.output_interval_days=10", "--set", "output.plot=false"]
tol = 1e-6 * EI

for T_C in (23, 38, 60):
    out = os.path.join(tmp, "T%d" % T_C)
    rc, _ = run(["run", chem, "-o", out, "--force", "--set", "environment.temperature_C=%d" % T_C] + common,
                check, "larive %d degC" % T_C)
    if rc:
        continue
    s = series(out)
    err = max(abs(e - EI * xi_closed(273.15 + T_C, t)) for t, e in zip(s["t_days"], s["eps_free_est"]))
    check(err <= tol, "%d degC: max |eps_free_est - eps_inf xi| = %.3g > %.3g" % (T_C, err, tol))
    # series.csv prints 10 significant digits
    check(max(abs(a - e / EI) for a, e in zip(s["reaction_degree"], s["eps_free_est"])) <= 1e-9,
          "%d degC: reaction_degree = eps_free_est / eps_inf" % T_C)
    check(all(abs(a - b) <= 1e-9 * EI for a, b in zip(s["mean_dD_over_D"], s["eps_free_est"])),
          "%d degC: mean_dD_over_D = eps_free_est" % T_C)
    check("imbibed_water_kg_m3" not in s and "gel_kg_m3" not in s,
          "%d degC: no water or gel columns for a model without them" % T_C)
    if T_C == 38:
        # half the expansion between tl - tc ln(...)? the latency time itself: xi(tl) = (1-e^{-tl/tc})/2
        t_half = next(t for t, e in zip(s["t_days"], s["eps_free_est"]) if e >= 0.5 * EI * (1 - math.exp(-TL0 / TC0)))
        check(abs(t_half - TL0) <= 10.0, "38 degC: half expansion near the latency time (got day %g)" % t_half)

history = [[0, 23], [150, 23], [160, 60], [600, 60]]
out = os.path.join(tmp, "ramp")
rc, _ = run(["run", chem, "-o", out, "--force", "--set",
             "environment.temperature_C=" + str(history).replace(" ", "")] + common, check, "larive ramp")
if rc == 0:
    s = series(out)
    ref = xi_rk4(history, s["t_days"])
    err = max(abs(e - EI * x) for e, x in zip(s["eps_free_est"], ref))
    check(err <= tol, "23 -> 60 degC ramp: max |eps_free_est - eps_inf xi_RK4| = %.3g > %.3g" % (err, tol))

rc, err_text = run(["run", chem, "-o", os.path.join(tmp, "bad"), "--force", "--set", "asr.model=larive2000",
                    "--set", "asr.front_diffusivity_mm2_day=0.01"])
check(rc == 2 and "asr.front_diffusivity_mm2_day" in err_text and "alnaggar2013" in err_text,
      "a key of another model is exit 2 naming key and model (rc %d: %s)" % (rc, err_text.strip()))
rc, err_text = run(["run", chem, "-o", os.path.join(tmp, "bad"), "--force", "--set", "asr.model=nosuch"])
check(rc == 2 and "asr.model" in err_text and "larive2000" in err_text,
      "an unknown model is exit 2 listing the known ones (rc %d: %s)" % (rc, err_text.strip()))

coupled = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")
out = os.path.join(tmp, "coupled")
rc, _ = run(["run", coupled, "-o", out, "--force", "--set", "asr.model=larive2000", "--set", "output.fields=false"],
            check, "larive coupled elastic")
if rc == 0:
    s = series(out)
    t_end, e_end = s["t_days"][-1], s["eps_axial"][-1]
    K = e_end / (EI * xi_closed(311.15, t_end))
    check(0.0 < K <= 1.0 + 1e-6, "coupled: free expansion factor K = %.4g in (0, 1]" % K)
    worst = max(abs(e / e_end - xi_closed(311.15, t) / xi_closed(311.15, t_end))
                for t, e in zip(s["t_days"], s["eps_axial"]))
    check(worst <= 1e-4, "coupled free expansion: max |eps_axial/eps_axial(end) - xi/xi(end)| = %.3g > 1e-4"
          % worst)
    check("imbibed_water_kg_m3" not in s, "coupled: no water column for a model without water")
check.finish()
