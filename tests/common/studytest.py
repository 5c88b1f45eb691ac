"""studytest.py — helpers for the tests of `lasr study` of coupled scenes: read study.csv and
recompute a row's error from the level folders' series.csv."""
import csv
import math
import os

from lasrtest import series

COLUMNS = ["level", "parameter", "value", "error", "wall_s", "status", "t_days", "cpu_s"]


def rows(out):
    with open(os.path.join(out, "study.csv")) as f:
        return list(csv.DictReader(f))


def header(out):
    with open(os.path.join(out, "study.csv")) as f:
        return f.readline().strip().split(",")


def level_series(out, level):
    return series(os.path.join(out, "level_%02d" % int(level)))


def recomputed(out, level):
    """(relative L2 error of eps_vol against level 0 over the common output times, last common
    time): the leading rows whose t_days equal the reference's."""
    ref, cur = level_series(out, 0), level_series(out, level)
    m = 0
    while (m < len(cur.get("t_days", [])) and m < len(ref["t_days"])
           and abs(cur["t_days"][m] - ref["t_days"][m]) <= 1e-9 * (1 + abs(ref["t_days"][m]))):
        m += 1
    num = sum((cur["eps_vol"][k] - ref["eps_vol"][k]) ** 2 for k in range(m))
    den = sum(ref["eps_vol"][k] ** 2 for k in range(m))
    return (math.sqrt(num / den) if den > 0 else float("nan")), (ref["t_days"][m - 1] if m else float("nan"))


def ladder(table, parameter):
    """The rows of one ladder, coarsest first."""
    return [r for r in table if r["parameter"] == parameter]


def decreasing(errors, floor=0.0):
    """Every error below the previous one, or both at or below `floor`."""
    return all(b < a or (a <= floor and b <= floor) for a, b in zip(errors, errors[1:]))
