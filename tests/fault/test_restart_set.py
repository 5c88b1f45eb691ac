"""test_restart_set.py — `lasr run --restart DIR --set KEY=VALUE` (issue 6: a run that
stopped, e.g. with exit 3 in heavy cracking, is continued with other solver settings).

Scene: tests/fault/data/checkpoint_small.yaml (elastic), 100 days, every coupling step a
synchronisation point, stopped by SIGINT once series.csv has 4 rows (as in
test_checkpoint_interrupt.py).

1. A key that changes what is computed (asr.alkali_kg_m3) is refused with exit code 2, a
   message naming the key and the rule, and the folder untouched (checkpoint.h5 and
   summary.json byte for byte).
2. solver.* and checkpoint.* keys are accepted: the restart with
   --set solver.newton_rtol=1e-10 finishes (exit 0, status ok) and the final checkpoint's
   saved scenario holds the new value (so that a further restart keeps it).
3. The form of interface.md, `lasr run SCENARIO.yaml [--set ...] --restart DIR`, on a second
   stopped run: the same scenario file with a changed physics key is refused (exit 2, the
   differing key named, folder untouched); the same file and --set as the original run plus
   a solver key restarts and finishes, and the final checkpoint holds the solver key.
"""
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
from lasrtest import LASR, SRC, TMP, Checks, fresh_tmp, n_rows, run, summary

check = Checks()
fresh_tmp()
scene = os.path.join(SRC, "tests/fault/data/checkpoint_small.yaml")
work = os.path.join(TMP, "stop")
args = ["run", scene, "-o", work, "--quiet", "--set", "checkpoint.every_steps=1", "--set",
        "checkpoint.every_minutes=1e5", "--set", "output.fields=false", "--set", "time.end_days=100"]


def stopped_run(folder):
    """Run the scene into folder and stop it by SIGINT at 4 rows; True if it stopped so."""
    a = args[:3] + [folder] + args[4:]
    p = subprocess.Popen([LASR] + a, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    sent = False
    while p.poll() is None:
        if not sent and n_rows(folder) >= 4:
            p.send_signal(signal.SIGINT)
            sent = True
        time.sleep(0.002)
    ok = sent and p.returncode == 130
    check(ok, "%s: stopped by SIGINT (exit %d: %s)" % (folder, p.returncode, p.stderr.read().strip()))
    return ok


def folder_bytes(folder):
    out = {}
    for name in ("checkpoint.h5", "summary.json"):
        with open(os.path.join(folder, name), "rb") as f:
            out[name] = f.read()
    return out


def final_scenario(folder):
    with h5py.File(os.path.join(folder, "checkpoint.h5"), "r") as f:
        final, yaml = int(f.attrs["final"]), f.attrs["scenario"]
    yaml = yaml.decode() if isinstance(yaml, bytes) else str(yaml)
    return final, yaml.replace("1.0e-10", "1e-10")


if stopped_run(work):
    before = folder_bytes(work)
    r = subprocess.run([LASR, "run", "--restart", work, "--set", "asr.alkali_kg_m3=4"], capture_output=True, text=True)
    check(r.returncode == 2 and "asr.alkali_kg_m3" in r.stderr and "solver.*" in r.stderr,
          "physics key refused with exit 2 naming it (exit %d: %s)" % (r.returncode, r.stderr.strip()))
    check(folder_bytes(work) == before, "refused restart left the folder untouched")
    rc, _ = run(["run", "--restart", work, "--quiet", "--set", "solver.newton_rtol=1e-10"], check,
                "restart with a solver key")
    if rc == 0:
        check(summary(work)["status"] == "ok", "restart finished")
        final, yaml = final_scenario(work)
        check(final == 1 and "1e-10" in yaml, "final checkpoint's scenario holds solver.newton_rtol 1e-10")

work2 = os.path.join(TMP, "stop2")
if stopped_run(work2):
    before = folder_bytes(work2)
    again = [scene] + args[4:]  # the original scenario file and --set, without run/-o
    r = subprocess.run([LASR, "run"] + again + ["--set", "asr.alkali_kg_m3=4", "--restart", work2],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "asr.alkali_kg_m3" in r.stderr,
          "scenario file with another physics key refused naming it (exit %d: %s)" % (r.returncode, r.stderr.strip()))
    check(folder_bytes(work2) == before, "refused restart left the folder untouched")
    rc, _ = run(["run"] + again + ["--set", "solver.newton_rtol=1e-10", "--restart", work2], check,
                "restart with the scenario file")
    if rc == 0:
        final, yaml = final_scenario(work2)
        check(summary(work2)["status"] == "ok" and final == 1 and "1e-10" in yaml,
              "restart from the scenario file finished with its solver key")
check.finish()
