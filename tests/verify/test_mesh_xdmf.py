"""test_mesh_xdmf.py — `lasr mesh` output opens in the usual tools.

mesh.xdmf is one Domain with a Spatial collection of two Uniform grids ("particles",
"facets"), the layout ParaView reads as a multiblock.  meshio (Debian python3-meshio)
reads a single Uniform grid per file, so each grid is cut out of mesh.xdmf verbatim
into its own file and read with meshio: this checks every DataItem's dimensions and
HDF5 path against the data (test_xdmf_readers.py reads the one-grid files lasr writes).
The mesh is written with output.mesh_detail=full, whose length and normal are checked.  Counts are compared with summary.json; every dataset of
mesh.h5 must carry a "units" attribute (h5dump).  Identities checked on the data:
sum of cell volumes = specimen volume, sum A*l = 3 V (round-off, rtol 1e-9).
"""
import json, os, subprocess, sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np

lasr = os.environ.get("LASR_BIN", "lasr")
src = os.environ.get("LASR_SOURCE_DIR", ".")
tmp = os.environ.get("LASR_TEST_TMP", "/tmp/lasr-test-xdmf")
subprocess.run(["rm", "-rf", tmp], check=True)
os.makedirs(tmp)
passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what, file=sys.stderr)


out = os.path.join(tmp, "mesh")
r = subprocess.run([lasr, "mesh", os.path.join(src, "scenarios/mesh_cube100.yaml"), "-o", out, "--quiet",
                    "--set", "output.mesh_detail=full"], capture_output=True, text=True)
check(r.returncode == 0, "lasr mesh exit code 0: " + r.stderr)
summary = json.load(open(os.path.join(out, "summary.json")))
tree = ET.parse(os.path.join(out, "mesh.xdmf"))
domain = tree.getroot().find("Domain")
collection = domain.find("Grid")
check(collection.get("CollectionType") == "Spatial", "spatial collection of grids")
grids = {g.get("Name"): g for g in collection.findall("Grid")}
check(set(grids) == {"particles", "facets"}, "grids particles and facets: %s" % list(grids))

meshes = {}
for name, grid in grids.items():
    root = ET.Element("Xdmf", Version="3.0")
    d = ET.SubElement(root, "Domain")
    d.append(grid)
    path = os.path.join(out, "only_%s.xdmf" % name)   # beside mesh.h5: same relative paths
    ET.ElementTree(root).write(path)
    meshes[name] = meshio.read(path)

p, f = meshes["particles"], meshes["facets"]
check(len(p.points) == summary["n_particles"], "particle count")
check(sum(len(c.data) for c in p.cells) == summary["n_particles"], "one vertex cell per particle")
check({"diameter", "boundary", "cell_volume"} <= set(p.point_data), "particle fields: %s" % list(p.point_data))
check(int(np.sum(p.point_data["boundary"])) == summary["n_particles"] - summary["n_aggregates"],
      "boundary flags count the boundary nodes")
check(0 < len(f.points) < 3 * summary["n_facets"], "facet triangles share their vertices")
check(f.cells[0].data.max() == len(f.points) - 1, "triangles index the shared vertices")
check(f.cells[0].type == "triangle" and len(f.cells[0].data) == summary["n_facets"], "facet triangles")
check({"area", "length", "normal"} <= set(f.cell_data), "facet fields: %s" % list(f.cell_data))
V = summary["volume_specimen_mm3"]
check(abs(V - 100.0 ** 3) < 1e-9 * V, "specimen volume")
check(abs(np.sum(p.point_data["cell_volume"]) - V) < 1e-9 * V, "cell volumes sum to the specimen volume")
A = f.cell_data["area"][0]
L = f.cell_data["length"][0]
check(abs(np.sum(A * L) - 3 * V) < 1e-9 * 3 * V, "sum A l = 3 V")
check(np.all(A > 0), "projected areas positive")
diam = p.point_data["diameter"]
agg = p.point_data["boundary"] == 0
check(np.all((diam[agg] >= 6.0) & (diam[agg] <= 12.0)), "aggregate diameters within [d_min, d_max]")

dump = subprocess.run(["h5dump", "-A", os.path.join(out, "mesh.h5")], capture_output=True, text=True).stdout
blocks = dump.split("DATASET ")[1:]
check(len(blocks) >= 15, "mesh.h5 holds the mesh datasets (%d)" % len(blocks))
for b in blocks:
    name = b.split('"')[1]
    check('ATTRIBUTE "units"' in b, "dataset %s has a units attribute" % name)

print("%d passed, %d failed" % (passed, failed))
sys.exit(0 if failed == 0 and passed > 0 else 1)
