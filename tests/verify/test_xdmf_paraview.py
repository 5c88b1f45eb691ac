"""test_xdmf_paraview.py — ParaView's XDMF 3 reader opens lasr's XDMF files (issue 15).

Runs pvpython (Debian's paraview package) on the files of `lasr mesh` (lean, the
default: facet triangles over shared vertices) and of the small coupled scene, and
compares what ParaView builds with the h5py reads: mesh.xdmf is a multiblock of the
particles (one point and one vertex cell per particle) and the facets (one triangle per
facet over the shared points), mesh_facets.xdmf the facet grid alone, the coupled
result_facets.xdmf a time series with every output row and its fields at the last time.
Skipped (exit 77) where pvpython is not installed.
"""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
from lasrtest import Checks, SRC, TMP, fresh_tmp, run, series, summary

pvpython = shutil.which("pvpython")
if not pvpython:
    print("pvpython not installed: skipped")
    sys.exit(77)

check = Checks()
fresh_tmp()

# Prints one JSON line per file: the blocks (points, cells, array names) at the last time.
PROBE = r"""
import json, sys
from paraview.simple import OpenDataFile
from paraview import servermanager as sm
def blocks(d):
    if d.IsA("vtkMultiBlockDataSet"):
        out, it = [], d.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            out += blocks(it.GetCurrentDataObject())
            it.GoToNextItem()
        return out
    names = lambda a: sorted(a.GetArrayName(i) for i in range(a.GetNumberOfArrays()))
    return [{"points": d.GetNumberOfPoints(), "cells": d.GetNumberOfCells(),
             "point_data": names(d.GetPointData()), "cell_data": names(d.GetCellData())}]
for path in sys.argv[1:]:
    r = OpenDataFile(path)
    ts = list(r.TimestepValues or [])
    r.UpdatePipeline(time=ts[-1] if ts else 0.0)
    print(json.dumps({"path": path, "times": ts, "blocks": blocks(sm.Fetch(r))}))
"""
probe = os.path.join(TMP, "probe.py")
with open(probe, "w") as f:
    f.write(PROBE)

mesh = os.path.join(TMP, "mesh")
run(["mesh", os.path.join(SRC, "scenarios/mesh_cube100.yaml"), "-o", mesh, "--quiet"], check, "lasr mesh")
coupled = os.path.join(TMP, "coupled")
run(["run", os.path.join(SRC, "tests/regress/data/coupled_small.yaml"), "-o", coupled, "--quiet"], check,
    "coupled run")
files = [os.path.join(mesh, "mesh.xdmf"), os.path.join(mesh, "mesh_facets.xdmf"),
         os.path.join(coupled, "result_facets.xdmf")]
r = subprocess.run([pvpython, "--force-offscreen-rendering", probe] + files, capture_output=True, text=True,
                   timeout=300)
got = {}
for line in r.stdout.splitlines():
    if line.startswith("{"):
        d = json.loads(line)
        got[os.path.basename(os.path.dirname(d["path"])) + "/" + os.path.basename(d["path"])] = d
check(r.returncode == 0 and len(got) == 3, "pvpython read the three files: %s" % r.stderr[-500:])

sm = summary(mesh)
with h5py.File(os.path.join(mesh, "mesh.h5"), "r") as h:
    n_points = len(h["mesh/facets/vertices"])
particles = {"points": sm["n_particles"], "cells": sm["n_particles"],
             "point_data": ["boundary", "cell_volume", "diameter"], "cell_data": []}
facets = {"points": n_points, "cells": sm["n_facets"], "point_data": [], "cell_data": ["area"]}
blocks = got.get("mesh/mesh.xdmf", {}).get("blocks")
check(blocks == [particles, facets], "mesh.xdmf: particles and facets blocks %s" % blocks)
blocks = got.get("mesh/mesh_facets.xdmf", {}).get("blocks")
check(blocks == [facets], "mesh_facets.xdmf: the facet grid %s" % blocks)

sc = summary(coupled)
t = series(coupled)["t_days"]
with h5py.File(os.path.join(coupled, "result.h5"), "r") as h:
    n_points = len(h["mesh/facets/vertices"])
d = got.get("coupled/result_facets.xdmf", {})
check(d.get("times") == t, "result_facets.xdmf: one time per output row %s" % d.get("times"))
want = {"points": n_points, "cells": sc["n_facets"], "point_data": [],
        "cell_data": ["area", "eigenstrain", "traction"]}
check(d.get("blocks") == [want], "result_facets.xdmf at the last time: %s" % d.get("blocks"))

check.finish()
