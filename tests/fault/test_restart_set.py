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


p = subprocess.Popen([LASR] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
sent = False
while p.poll() is None:
    if not sent and n_rows(work) >= 4:
        p.send_signal(signal.SIGINT)
        sent = True
    time.sleep(0.002)
check(sent and p.returncode == 130, "stopped by SIGINT (exit %d: %s)" % (p.returncode, p.stderr.read().strip()))


def folder_bytes():
    out = {}
    for name in ("checkpoint.h5", "summary.json"):
        with open(os.path.join(work, name), "rb") as f:
            out[name] = f.read()
    return out


if sent and p.returncode == 130:
    before = folder_bytes()
    r = subprocess.run([LASR, "run", "--restart", work, "--set", "asr.alkali_kg_m3=4"], capture_output=True, text=True)
    check(r.returncode == 2 and "asr.alkali_kg_m3" in r.stderr and "solver.*" in r.stderr,
          "physics key refused with exit 2 naming it (exit %d: %s)" % (r.returncode, r.stderr.strip()))
    check(folder_bytes() == before, "refused restart left the folder untouched")
    rc, _ = run(["run", "--restart", work, "--quiet", "--set", "solver.newton_rtol=1e-10"], check,
                "restart with a solver key")
    if rc == 0:
        check(summary(work)["status"] == "ok", "restart finished")
        with h5py.File(os.path.join(work, "checkpoint.h5"), "r") as f:
            final, yaml = int(f.attrs["final"]), f.attrs["scenario"]
        yaml = yaml.decode() if isinstance(yaml, bytes) else str(yaml)
        check(final == 1 and "1e-10" in yaml.replace("1.0e-10", "1e-10"),
              "final checkpoint's scenario holds solver.newton_rtol 1e-10")
check.finish()
