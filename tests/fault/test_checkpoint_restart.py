"""test_checkpoint_restart.py — kill-and-restart of a coupled run (issue 8).

Scene: tests/fault/data/checkpoint_small.yaml (361 particles, elastic law, 200 days, a row
every 10 days, fields every second row, a checkpoint every fifth coupling step and at t = 0).

1. The uninterrupted run finishes (exit 0) and leaves a final checkpoint: final = 1,
   t_days = 200, /mech/q equal to the displacement and rotation of the last field step of
   result.h5 (the same array written twice: exact), the saved series rows equal to
   series.csv (%.10g of the same doubles: exact as text).
2. The same run is SIGKILLed at several moments (when series.csv reaches randomly drawn
   row counts, and after randomly drawn delays, which may fall inside a checkpoint or
   result.h5 write), and restarted with `lasr run --restart DIR` (killed again the same
   way) until it finishes.  After every kill: series.csv holds only complete rows (header
   field count, every field a number, the file ends with a newline), result.h5 opens with
   h5py and has /mesh, summary.json is absent.  At the end series.csv equals the
   uninterrupted run's in every column but wall_s, character for character (the
   synchronisation points make the continuation bit-identical: run_coupled.c banner), and
   result.h5 has the same steps with bit-identical displacements.
3. Refusals (exit 2, nothing changed): --restart of a finished folder; with -o (the
   continuation stays in its folder; a scenario file is accepted, interface.md, and
   checked against the saved scene in test_restart_set.py); of a folder without checkpoint; of a checkpoint whose mesh hash does not match
   the regenerated mesh (series.csv is left as it was).
"""
import os
import random
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
import numpy as np
from lasrtest import LASR, SRC, TMP, Checks, fresh_tmp, n_rows, run

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/fault/data/checkpoint_small.yaml")
rng = random.Random(8)  # issue 8: the draws are fixed, the kill moments still depend on timing


def text_without_wall(folder):
    with open(os.path.join(folder, "series.csv")) as f:
        lines = f.read().splitlines()
    hdr = lines[0].split(",")
    w = hdr.index("wall_s")
    return [",".join(v for i, v in enumerate(l.split(",")) if i != w) for l in lines]


def outputs_valid(folder, what):
    """The output invariants after a kill."""
    p = os.path.join(folder, "series.csv")
    if os.path.exists(p):
        with open(p) as f:
            txt = f.read()
        lines = txt.splitlines()
        n = len(lines[0].split(",")) if lines else 0
        ok = txt == "" or txt.endswith("\n")
        for l in lines[1:]:
            vals = l.split(",")
            try:
                [float(v) for v in vals]
            except ValueError:
                ok = False
            ok = ok and len(vals) == n
        check(ok, "%s: series.csv has only complete rows" % what)
    p = os.path.join(folder, "result.h5")
    if os.path.exists(p):
        try:
            with h5py.File(p, "r") as f:
                ok = "mesh" in f and "provenance" in f
        except OSError as e:
            ok = False
            print("result.h5:", e, file=sys.stderr)
        check(ok, "%s: result.h5 opens and has /mesh" % what)
    check(not os.path.exists(os.path.join(folder, "summary.json")), "%s: no summary.json" % what)


def start(args):
    return subprocess.Popen([LASR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def kill_when(proc, folder, rows=None, delay=None):
    """SIGKILL proc once series.csv has `rows` rows or after `delay` s; False if it ended first."""
    t0 = time.time()
    while proc.poll() is None:
        if (rows is not None and n_rows(folder) >= rows) or (delay is not None and time.time() - t0 >= delay):
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            return True
        time.sleep(0.002)
    return False


# 1. the uninterrupted run
ref = os.path.join(TMP, "ref")
t0 = time.time()
rc, err = run(["run", scene, "-o", ref, "--quiet"], check, "uninterrupted run")
t_ref = time.time() - t0
if rc != 0:
    check.finish()
ref_text = text_without_wall(ref)
n_ref = len(ref_text) - 1
with h5py.File(os.path.join(ref, "checkpoint.h5"), "r") as cp, h5py.File(os.path.join(ref, "result.h5"), "r") as r:
    check(cp.attrs["final"] == 1 and cp.attrs["t_days"] == 200.0, "final checkpoint at day 200")
    last = sorted(r["steps"].keys())[-1]
    q = cp["mech/q"][...]
    check(np.array_equal(q[:, :3], r["steps"][last]["displacement"][...]) and
          np.array_equal(q[:, 3:], r["steps"][last]["rotation"][...]),
          "final checkpoint q = last field step of result.h5")
    rows = cp["series/rows"][...]
    cols = cp.attrs["columns"].decode().split(",")
    ref_steps = {k: r["steps"][k]["displacement"][...] for k in r["steps"]}
with open(os.path.join(ref, "series.csv")) as f:
    csv_all = f.read().splitlines()
csv_lines = csv_all[1:]
# the checkpoint holds every column; series.csv those the scene computes
keep = [cols.index(c) for c in csv_all[0].split(",")]
saved = [",".join("%.10g" % rows[r, i] for i in keep) for r in range(rows.shape[0])]
check(saved == csv_lines, "checkpoint series rows = series.csv (%d rows)" % len(csv_lines))

# 2. kill at several moments, restart until finished
work = os.path.join(TMP, "killed")
plan = [("rows", rng.randint(1, n_ref // 3)), ("delay", rng.uniform(0.05, 0.5) * t_ref),
        ("rows", rng.randint(n_ref // 3, 2 * n_ref // 3)), ("delay", rng.uniform(0.02, 0.3) * t_ref),
        ("rows", rng.randint(2 * n_ref // 3, n_ref - 1))]
kills = restarts = 0
proc = start(["run", scene, "-o", work, "--quiet"])
for attempt in range(12):
    kind, v = plan[attempt] if attempt < len(plan) else (None, None)
    if kind is not None and kill_when(proc, work, **{kind: v}):
        kills += 1
        outputs_valid(work, "after kill %d (%s %.3g)" % (kills, kind, v))
    else:
        err = proc.stderr.read()
        check(proc.wait() == 0, "run/restart finished: %s" % err.strip())
        break
    if os.path.exists(os.path.join(work, "checkpoint.h5")):
        proc = start(["run", "--restart", work, "--quiet"])
        restarts += 1
    else:
        # killed before the t = 0 checkpoint: nothing to continue, start over
        proc = start(["run", scene, "-o", work, "--quiet", "--force"])
check(kills >= 2 and restarts >= 2, "killed %d times, restarted %d times" % (kills, restarts))
if os.path.exists(os.path.join(work, "summary.json")):
    got = text_without_wall(work)
    check(got == ref_text, "series.csv after kills and restarts = uninterrupted (%d vs %d rows%s)" %
          (len(got) - 1, n_ref, "" if got == ref_text else
           ", first difference: %s" % next(((a, b) for a, b in zip(got, ref_text) if a != b), None)))
    with h5py.File(os.path.join(work, "result.h5"), "r") as r:
        same = sorted(r["steps"].keys()) == sorted(ref_steps.keys()) and all(
            np.array_equal(r["steps"][k]["displacement"][...], ref_steps[k]) for k in ref_steps)
        check(same, "result.h5 steps bit-identical (%d steps)" % len(ref_steps))
        check(len(r["series"]["t_days"]) == n_ref, "result.h5 /series has every row")

# 3. refusals
rc, err = run(["run", "--restart", ref, "--quiet"])
check(rc == 2 and "finished" in err, "restart of a finished run: exit 2 (%d: %s)" % (rc, err.strip()))
rc, err = run(["run", scene, "--restart", ref, "-o", os.path.join(TMP, "elsewhere"), "--quiet"])
check(rc == 2 and "-o" in err and not os.path.exists(os.path.join(TMP, "elsewhere")),
      "restart with -o: exit 2 (%d: %s)" % (rc, err.strip()))
empty = os.path.join(TMP, "empty")
os.makedirs(empty)
rc, err = run(["run", "--restart", empty, "--quiet"])
check(rc == 2 and "checkpoint" in err, "restart without checkpoint: exit 2 (%d: %s)" % (rc, err.strip()))
os.unlink(os.path.join(ref, "summary.json"))
with h5py.File(os.path.join(ref, "checkpoint.h5"), "r+") as cp:
    cp.attrs.modify("mesh_hash", np.uint64(int(cp.attrs["mesh_hash"]) ^ 1))
with open(os.path.join(ref, "series.csv")) as f:
    before = f.read()
rc, err = run(["run", "--restart", ref, "--quiet"])
with open(os.path.join(ref, "series.csv")) as f:
    after = f.read()
check(rc == 2 and "mesh" in err, "restart with another mesh: exit 2 (%d: %s)" % (rc, err.strip()))
check(before == after, "a refused restart leaves series.csv as it was")
check.finish()
