"""test_checkpoint_ldpm.py — kill-and-restart of a coupled run with the cracking law (issue 8).

Scene: tests/fault/data/checkpoint_small.yaml with physics.mechanics: ldpm (Cusatis 2011
law, facet history), d_min 10 mm (197 particles, for speed), 120 days (the first facets
crack between days 100 and 110, 4 % by day 120), no per-step fields, a checkpoint every
third coupling step.

1. The uninterrupted run finishes; its final checkpoint carries the facet history
   (/mech/history, n_hist × n_facets, n_hist > 0) read back through h5py.
2. The run is SIGKILLed once series.csv has its day-100 row (before cracking) and again,
   after a restart, once it has its day-110 row (cracking under way); each kill leaves a
   checkpoint later than the previous one, whose history differs from the final one (the
   history moves while facets crack: a checkpoint that did not save it could not
   continue).  After the last restart the series (every column but wall_s, including
   cracked_facet_fraction) equals the uninterrupted run's character for character.
3. The run takes the default equilibrium path of the cracking law, the pseudo-dynamic
   stiffness_relaxation (summary stats.equilibrium_path), whose state between equilibria
   includes the velocity and momentum of the last pseudo step and the slowest-mode
   estimate: every checkpoint carries them (/mech/velocity, /mech/momentum, shape
   [n_particles, 6], not all zero once the expansion has started; the attribute
   slowest_mode > 0), so the bit-identical
   continuation of item 2 goes through the pseudo-dynamic path.
"""
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
import numpy as np
from lasrtest import LASR, SRC, TMP, Checks, fresh_tmp, n_rows, run, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/fault/data/checkpoint_small.yaml")
opts = ["--quiet", "--set", "physics.mechanics=ldpm", "--set", "time.end_days=120", "--set",
        "output.fields=false", "--set", "checkpoint.every_steps=3", "--set", "mesostructure.d_min_mm=10"]


def text_without_wall(folder):
    with open(os.path.join(folder, "series.csv")) as f:
        lines = f.read().splitlines()
    w = lines[0].split(",").index("wall_s")
    return [",".join(v for i, v in enumerate(l.split(",")) if i != w) for l in lines]


def kill_at_rows(args, folder, rows):
    """Start lasr with args, SIGKILL it once series.csv has `rows` rows; False if it ended first."""
    p = subprocess.Popen([LASR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while p.poll() is None:
        if n_rows(folder) >= rows:
            p.send_signal(signal.SIGKILL)
            p.wait()
            return True
        time.sleep(0.002)
    return False


def checkpoint(folder):
    with h5py.File(os.path.join(folder, "checkpoint.h5"), "r") as f:
        return float(f.attrs["t_days"]), f["mech/history"][...] if "history" in f["mech"] else None


def dynamic_state(folder):
    """(velocity, momentum, slowest_mode) of the checkpoint, None where absent."""
    with h5py.File(os.path.join(folder, "checkpoint.h5"), "r") as f:
        m = f["mech"]
        return (m["velocity"][...] if "velocity" in m else None, m["momentum"][...] if "momentum" in m else None,
                float(f.attrs["slowest_mode"]) if "slowest_mode" in f.attrs else None)


def check_dynamic_state(folder, what):
    v, mo, lam = dynamic_state(folder)
    ok = v is not None and mo is not None and v.shape == mo.shape and v.ndim == 2 and v.shape[1] == 6
    check(ok and np.any(v != 0) and np.any(mo != 0) and lam is not None and lam > 0,
          "%s checkpoint holds the pseudo-dynamic state (velocity %s, slowest mode %s)"
          % (what, None if v is None else v.shape, lam))


ref = os.path.join(TMP, "ref")
rc, err = run(["run", scene, "-o", ref] + opts, check, "uninterrupted ldpm run")
if rc != 0:
    check.finish()
ref_text = text_without_wall(ref)
t_fin, h_fin = checkpoint(ref)
with h5py.File(os.path.join(ref, "checkpoint.h5"), "r") as f:
    nf = int(f.attrs["n_facets"])
check(t_fin == 120.0 and h_fin is not None and h_fin.ndim == 2 and h_fin.shape[0] > 0 and h_fin.shape[1] == nf,
      "final checkpoint with the facet history (%s)" % (None if h_fin is None else h_fin.shape,))
check(summary(ref)["stats"].get("equilibrium_path") == "stiffness_relaxation", "pseudo-dynamic path by default")
check_dynamic_state(ref, "final")

work = os.path.join(TMP, "killed")
t_prev = -1.0
killed = kill_at_rows(["run", scene, "-o", work] + opts, work, 11)   # rows 0..100 written
for target in (12, None):                                            # row 110, then to the end
    check(killed, "killed at %s rows" % n_rows(work))
    if not killed:
        break
    t_ck, h_ck = checkpoint(work)
    check(t_ck > t_prev and t_ck < 120.0, "checkpoint at day %.4g after the previous (%.4g)" % (t_ck, t_prev))
    check(h_ck is not None and not np.array_equal(h_ck, h_fin),
          "the checkpoint's history (day %.4g) differs from the final one" % t_ck)
    if t_ck >= 100.0:  # before the expansion starts nothing moves: the state is exactly at rest
        check_dynamic_state(work, "day %.4g" % t_ck)
    t_prev = t_ck
    if target is None:
        rc, err = run(["run", "--restart", work, "--quiet"], check, "last restart")
        break
    killed = kill_at_rows(["run", "--restart", work, "--quiet"], work, target)
got = text_without_wall(work) if os.path.exists(os.path.join(work, "summary.json")) else []
check(got == ref_text, "ldpm series after two kills = uninterrupted (%d vs %d rows%s)" % (
    len(got) - 1, len(ref_text) - 1,
    "" if got == ref_text else ", first difference: %s" % (next(((a, b) for a, b in zip(got, ref_text) if a != b),
                                                                 None),)))
check.finish()
