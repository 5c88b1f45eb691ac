"""lasrtest.py — helpers for lasr's Python tests: run the binary, read outputs, count checks."""
import csv
import json
import os
import subprocess
import sys

LASR = os.environ.get("LASR_BIN", "lasr")
SRC = os.environ.get("LASR_SOURCE_DIR", ".")
TMP = os.environ.get("LASR_TEST_TMP", "/tmp/lasr-test-py")


class Checks:
    def __init__(self):
        self.passed = self.failed = 0

    def __call__(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failed += 1
            print("FAIL:", what, file=sys.stderr)
        return ok

    def finish(self):
        print("%d passed, %d failed" % (self.passed, self.failed))
        sys.exit(0 if self.failed == 0 and self.passed > 0 else 1)


def fresh_tmp():
    subprocess.run(["rm", "-rf", TMP], check=True)
    os.makedirs(TMP)
    return TMP


def run(args, check=None, what="lasr"):
    """Run lasr with args; returns (exit code, stderr)."""
    r = subprocess.run([LASR] + list(args), capture_output=True, text=True)
    if check is not None:
        check(r.returncode == 0, "%s: exit code %d: %s" % (what, r.returncode, r.stderr.strip()))
    return r.returncode, r.stderr


def series(folder):
    """series.csv of a run folder (or a .csv file) as a dict column name -> list of floats."""
    path = folder if folder.endswith(".csv") else os.path.join(folder, "series.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def n_rows(folder):
    """Complete data rows in folder/series.csv so far (0 before it exists): lets the fault
    tests act on a running process at a given point of its output."""
    try:
        with open(os.path.join(folder, "series.csv")) as f:
            return max(0, f.read().count("\n") - 1)
    except OSError:
        return 0


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)
