"""goldlib.py — shared by the gold-file regression tests of the cracking law
(test_coupled_ldpm_gold.py, test_mech_tension_gold.py, test_mech_compression_gold.py).

Environment:
  LASR_UPDATE_GOLD=1   update mode: rewrite the test's gold files from the current build and
                       record which commit and build produced them (gold/<name>.provenance);
                       tests/regress/regen_gold.sh does this through ctest.
  LASR_GOLD_SET="K=V ..."  extra --set overrides for the test's runs (not with update mode):
                       e.g. LASR_GOLD_SET=material.sigma_t_MPa=4.1106 shows that a 2 % change
                       of a physics parameter fails the comparison, i.e. the tolerances mean
                       something (tests/regress/README.md).
The gold files hold only deterministic columns: wall_s and counters (newton_iterations) are
left out (architecture: counters and timers never go into regression files).
"""
import csv
import datetime
import json
import os
import platform
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import LASR, SRC  # noqa: E402

GOLD_DIR = os.path.join(SRC, "tests", "regress", "gold")
UPDATE = os.environ.get("LASR_UPDATE_GOLD") == "1"
EXTRA_SET = os.environ.get("LASR_GOLD_SET", "").split()
if UPDATE and EXTRA_SET:
    sys.exit("goldlib: LASR_GOLD_SET and LASR_UPDATE_GOLD together would write a perturbed gold")


def extra_set_args():
    out = []
    for kv in EXTRA_SET:
        out += ["--set", kv]
    return out


def gold_path(name):
    return os.path.join(GOLD_DIR, name)


def write_csv_without(src, dst, drop):
    """Copy series.csv src to dst byte for byte in the kept columns (no reformatting)."""
    with open(src) as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if c not in drop]
    with open(dst, "w") as f:
        for r in rows:
            f.write(",".join(r[i] for i in keep) + "\n")


def csv_lines_without(path, drop):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if c not in drop]
    return [",".join(r[i] for i in keep) for r in rows]


def write_json(obj, dst):
    with open(dst, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.write("\n")


def read_json(path):
    with open(path) as f:
        return json.load(f)


def _git(*args):
    try:
        r = subprocess.run(["git", "-C", SRC] + list(args), capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else "unknown"
    except OSError:
        return "unknown"


def _cmake_cache(key):
    cache = os.path.join(os.path.dirname(os.path.abspath(LASR)), "CMakeCache.txt")
    try:
        with open(cache) as f:
            for line in f:
                if line.startswith(key + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def write_provenance(name, test, command, gold_files, notes=""):
    """gold/<name>.provenance: which commit, working tree and build wrote the gold files."""
    code = ["src", "models", "include", "CMakeLists.txt", "cmake"]
    dirty = _git("status", "--porcelain", "--", *code)
    dirty_files = [l[3:] for l in dirty.splitlines() if l.strip()] if dirty != "unknown" else []
    diff_sha = "none"
    if dirty_files:
        r = subprocess.run("git -C '%s' diff HEAD -- %s | sha1sum" % (SRC, " ".join(code)),
                           shell=True, capture_output=True, text=True)
        diff_sha = r.stdout.split()[0] if r.returncode == 0 and r.stdout else "unknown"
    cc = _cmake_cache("CMAKE_C_COMPILER")
    try:
        cc_version = subprocess.run([cc, "--version"], capture_output=True,
                                    text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        cc_version = "unknown"
    version = subprocess.run([LASR, "--version"], capture_output=True, text=True).stdout.strip()
    build_type = _cmake_cache("CMAKE_BUILD_TYPE")
    lines = [
        "# Written by the update mode of %s (LASR_UPDATE_GOLD=1, tests/regress/regen_gold.sh);"
        % test,
        "# do not edit by hand.  The commit that adds the regenerated gold says why the answers"
        " changed.",
        "gold: " + " ".join(gold_files),
        "command: " + command,
        "commit: %s (%s)" % (_git("rev-parse", "HEAD"), _git("log", "-1", "--format=%s")[:100]),
        "worktree: " + ("clean (src, models, include, CMake files)" if not dirty_files else
                        "%d uncommitted files in src/models/include/CMake (git diff HEAD sha1 %s):"
                        " %s" % (len(dirty_files), diff_sha, " ".join(dirty_files))),
        "lasr: " + version,
        "build: CMAKE_BUILD_TYPE=%s, C flags '%s', LASR_WERROR=%s, compiler %s (%s)" % (
            build_type, _cmake_cache("CMAKE_C_FLAGS_" + build_type.upper()),
            _cmake_cache("LASR_WERROR"), cc, cc_version),
        "host: %s %s, python %s" % (platform.system(), platform.machine(),
                                    platform.python_version()),
        "date: " + datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
    ]
    if notes:
        lines.append("notes: " + notes)
    with open(gold_path(name + ".provenance"), "w") as f:
        f.write("\n".join(lines) + "\n")


def compare_column(check, got, want, col, rtol, atol, rows=None, label=""):
    """|got - want| <= atol + rtol |want| in every row of `rows` (default: all); reports
    the worst row as a fraction of its tolerance, so a near miss shows before it fails."""
    if col not in want or col not in got:
        check(False, "%s: column %s in run and gold" % (label, col))
        return
    g, w = got[col], want[col]
    if rows is None:
        check(len(g) == len(w), "%s %s: %d rows as gold (got %d)" % (label, col, len(w), len(g)))
    n = min(len(g), len(w))                 # on a row-count miss, still compare the rows both have
    idx = [i for i in (range(len(w)) if rows is None else rows) if i < n]
    worst, worst_i, misses = 0.0, -1, []
    for i in idx:
        err, tol = abs(g[i] - w[i]), atol + rtol * abs(w[i])
        frac = err / tol if tol > 0 else (0.0 if err == 0 else float("inf"))
        if frac > worst:
            worst, worst_i = frac, i
        if frac > 1:
            misses.append("row %d: %.10g vs gold %.10g" % (i, g[i], w[i]))
    what = "%s %s within rtol %.3g + atol %.3g of gold (%s)" % (
        label, col, rtol, atol, "exact" if worst == 0 else
        "worst: row %d at %.3g of its tolerance" % (worst_i, worst))
    if check(not misses, what + "; misses: %s" % misses[:3]):
        print("ok:", what)
    return worst
