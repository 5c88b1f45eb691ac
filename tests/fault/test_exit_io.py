"""test_exit_io.py — an output folder that cannot be written, or a disk that fills up,
ends the run with exit code 4 (interface.md), one clear "lasr: error:" line naming the
path and the system's reason, and outputs that are still valid: series.csv holds only
complete rows, summary.json is absent or complete JSON, result.h5 is absent or whole.

Cases that work for every user on every machine:
  - the folder's parent is a regular file (ENOTDIR), or lies under /proc (ENOENT);
  - a size-limited process (RLIMIT_FSIZE, with SIGXFSZ ignored so write() fails with
    EFBIG instead of killing): below one 4 KiB block the probe of the folder fails
    before anything is written; at 5 000 B series.csv (8.5 kB when complete) fails
    midway; at 200 kB result.h5 of the coupled scene (MBs when complete) fails.
Cases that need a real file system (root with mount rights, else SKIP lines):
  - a read-only tmpfs (root ignores chmod, so chmod 0555 is used only for non-root);
  - a 64 KiB tmpfs filled to the last block (ENOSPC), and one with room for the
    probe but not for the whole series.
"""
import json
import os
import resource
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from lasrtest import Checks, LASR, SRC, fresh_tmp

check = Checks()
tmp = fresh_tmp()
chem = os.path.join(SRC, "scenarios/chem_ctp_38C.yaml")
coupled = os.path.join(SRC, "tests/regress/data/coupled_small.yaml")
CHEM_SET = ["--set", "output.plot=false"]


def run(args, fsize=None):
    def limit():
        # SIG_IGN survives exec, so the limit makes write() fail with EFBIG
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
    r = subprocess.run([LASR] + args, capture_output=True, text=True,
                       preexec_fn=limit if fsize else None)
    return r.returncode, r.stderr


def expect_io(name, args, needles, fsize=None):
    rc, err = run(args, fsize)
    check(rc == 4, "%s: exit code 4 (got %d): %s" % (name, rc, err.strip()))
    lines = [l for l in err.splitlines() if l.startswith("lasr: error:")]
    check(len(lines) == 1, "%s: one error line, got: %r" % (name, err))
    for n in needles:
        check(n in err, "%s: %r in the message %r" % (name, n, err.strip()))
    return err


def outputs_valid(name, d, want_summary=None):
    """Every file under its final name is whole: rows complete, JSON parses."""
    csv = os.path.join(d, "series.csv")
    if os.path.exists(csv):
        data = open(csv, "rb").read()
        lines = data.split(b"\n")
        check(data.endswith(b"\n"), "%s: series.csv ends with a complete line" % name)
        ncol = lines[0].count(b",") + 1
        bad = [l for l in lines[1:-1] if l.count(b",") + 1 != ncol]
        check(not bad, "%s: every row of series.csv has %d columns (bad: %r)" % (name, ncol, bad[:2]))
    summ = os.path.join(d, "summary.json")
    if os.path.exists(summ):
        try:
            s = json.load(open(summ))
        except ValueError as e:
            s = None
            check(False, "%s: summary.json is complete JSON: %s" % (name, e))
        if s is not None and want_summary:
            check(s.get("status") == want_summary, "%s: summary status %s: %r" % (name, want_summary, s.get("status")))
    h5 = os.path.join(d, "result.h5")
    if os.path.exists(h5):
        check(open(h5, "rb").read(8) == b"\x89HDF\r\n\x1a\n", "%s: result.h5 has the HDF5 signature" % name)
        if subprocess.run(["which", "h5dump"], capture_output=True).returncode == 0:
            r = subprocess.run(["h5dump", "-H", h5], capture_output=True)
            check(r.returncode == 0, "%s: h5dump opens result.h5" % name)
    for f in os.listdir(d) if os.path.isdir(d) else []:
        check(not f.endswith(".tmp"), "%s: no temporary file left: %s" % (name, f))


# -- folders that cannot be created -------------------------------------------------
afile = os.path.join(tmp, "a_file")
open(afile, "w").write("x")
expect_io("parent is a file", ["run", chem, "-o", os.path.join(afile, "out"), "--quiet"] + CHEM_SET,
          [afile + "/out", "Not a directory"])
check(open(afile).read() == "x", "parent is a file: the file is untouched")
expect_io("under /proc", ["run", chem, "-o", "/proc/self/lasr-out", "--quiet"] + CHEM_SET,
          ["/proc/self/lasr-out", "cannot create the output folder"])

# -- size-limited process (RLIMIT_FSIZE) -------------------------------------------
d = os.path.join(tmp, "fsize_probe")
expect_io("fsize 1000 B: probe", ["run", chem, "-o", d, "--quiet"] + CHEM_SET,
          ["not writable", "File too large"], fsize=1000)
check(os.listdir(d) == [], "fsize 1000 B: nothing written into the folder: %r" % os.listdir(d))

d = os.path.join(tmp, "fsize_csv")
expect_io("fsize 5000 B: series.csv", ["run", chem, "-o", d, "--quiet"] + CHEM_SET,
          [d + "/series.csv", "File too large"], fsize=5000)
outputs_valid("fsize 5000 B", d, want_summary="failed")
csv_size = os.path.getsize(os.path.join(d, "series.csv"))
# the header and some rows fit; the row that crossed 5000 B is cut off again
check(1000 < csv_size <= 5000, "fsize 5000 B: series.csv keeps the rows that fit (%d B)" % csv_size)
check(os.path.exists(os.path.join(d, "summary.json")), "fsize 5000 B: summary.json (1 kB) written")

d = os.path.join(tmp, "fsize_h5")
expect_io("fsize 200 kB: result.h5", ["run", coupled, "-o", d, "--quiet", "--set", "time.end_days=20"],
          [d + "/result.h5"], fsize=200000)
outputs_valid("fsize 200 kB", d, want_summary="failed")
check(not os.path.exists(os.path.join(d, "result.h5")), "fsize 200 kB: no truncated result.h5")


# -- real file systems: read-only and full --------------------------------------------
def mount(*args):
    return subprocess.run(["mount"] + list(args), capture_output=True).returncode == 0


def umount(p):
    subprocess.run(["umount", "-l", p], capture_output=True)


mnt = os.path.join(tmp, "mnt")
os.makedirs(mnt)
if os.geteuid() == 0:
    if mount("-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt):
        try:
            if mount("-o", "remount,ro", mnt):
                expect_io("read-only tmpfs, new folder", ["run", chem, "-o", mnt + "/out", "--quiet"] + CHEM_SET,
                          [mnt + "/out", "Read-only file system"])
                expect_io("read-only tmpfs, the mount point", ["run", chem, "-o", mnt, "--quiet"] + CHEM_SET,
                          [mnt, "Read-only file system"])
            else:
                print("SKIP: read-only case: remount,ro refused")
        finally:
            umount(mnt)
        for fill_kb, name, needle in ((64, "tmpfs full", "not writable"), (56, "tmpfs 8 KiB left", "series.csv")):
            if not mount("-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt):
                print("SKIP: %s: mount refused" % name)
                continue
            try:
                with open(os.path.join(mnt, "fill"), "wb") as f:
                    try:
                        f.write(b"\0" * (fill_kb * 1024))
                        f.flush()
                    except OSError:
                        pass  # full: exactly what is wanted
                out = os.path.join(mnt, "out")
                expect_io(name, ["run", chem, "-o", out, "--quiet"] + CHEM_SET,
                          [needle, "No space left on device"])
                outputs_valid(name, out)
            finally:
                umount(mnt)
    else:
        print("SKIP: read-only and full-disk cases: mount -t tmpfs refused (no CAP_SYS_ADMIN)")
else:
    os.makedirs(os.path.join(tmp, "ro"))
    os.chmod(os.path.join(tmp, "ro"), 0o555)
    expect_io("read-only folder (chmod)", ["run", chem, "-o", os.path.join(tmp, "ro", "out"), "--quiet"] + CHEM_SET,
              ["Permission denied"])
    os.chmod(os.path.join(tmp, "ro"), 0o755)
    print("SKIP: full-disk tmpfs cases need root")

check.finish()
