"""test_xdmf_readers.py — the one-grid XDMF files open directly in meshio (issue 15).

1. `lasr mesh` (lean, the default): meshio.read("mesh_particles.xdmf") and
   meshio.read("mesh_facets.xdmf") give one point and one vertex cell per particle, and
   one triangle per facet over the shared vertex points; every point, cell and field
   equals the h5py read of mesh.h5; mesh.xdmf stays ParaView's Spatial collection.
2. Shared vertices are the tessellation's points: with output.mesh_detail=full, what
   README.md says the lean file leaves out is recomputed from the indexed triangles and
   equals the stored detail: the centroid (T+F+E)/3, the area vector ½(F−T)×(E−T)
   pointing along n, the sub-volumes of (x_i, T, F, E) and (x_j, T, F, E), the length
   and n from the nodes (rtol 1e-12: the same formulas, summation order aside).
3. Results: meshio's TimeSeriesReader opens result_particles.xdmf and result_facets.xdmf
   of a coupled run (every output row a step) and of a mechanics scene (one step), with
   the mesh counts and the step fields equal to the h5py reads of result.h5.
4. `lasr describe output` lists output.mesh_detail.
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
import h5py
import meshio
import numpy as np
from lasrtest import Checks, LASR, SRC, TMP, fresh_tmp, run, series, summary

check = Checks()
fresh_tmp()


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a, b)


def one_cell_block(mesh, kind):
    return len(mesh.cells) == 1 and mesh.cells[0].type == kind


# 1. lasr mesh, lean
out = os.path.join(TMP, "mesh")
run(["mesh", os.path.join(SRC, "scenarios/mesh_cube100.yaml"), "-o", out, "--quiet"], check, "lasr mesh")
sm = summary(out)
npart, nfac = sm["n_particles"], sm["n_facets"]
p = meshio.read(os.path.join(out, "mesh_particles.xdmf"))
f = meshio.read(os.path.join(out, "mesh_facets.xdmf"))
with h5py.File(os.path.join(out, "mesh.h5"), "r") as h:
    x, diam, bnd = h["mesh/particles/x"][()], h["mesh/particles/diameter"][()], h["mesh/particles/boundary"][()]
    cvol = h["mesh/particles/cell_volume"][()]
    verts, tri, area = h["mesh/facets/vertices"][()], h["mesh/facets/triangles"][()], h["mesh/facets/area"][()]
    lean_names = set(h["mesh/facets"].keys())
check(len(p.points) == npart, "particles: %d points for %d particles" % (len(p.points), npart))
check(one_cell_block(p, "vertex") and len(p.cells[0].data) == npart, "particles: one vertex cell per particle")
check(same(p.points, x), "particle points = /mesh/particles/x")
check(same(p.point_data.get("diameter"), diam), "particle diameter = /mesh/particles/diameter")
check(same(p.point_data.get("boundary"), bnd), "particle boundary = /mesh/particles/boundary")
check(same(p.point_data.get("cell_volume"), cvol), "particle cell_volume = /mesh/particles/cell_volume")
check(int(np.sum(bnd)) == npart - sm["n_aggregates"], "boundary flags count the boundary nodes")
check(one_cell_block(f, "triangle") and len(f.cells[0].data) == nfac,
      "facets: %d triangles for %d facets" % (len(f.cells[0].data) if f.cells else -1, nfac))
check(same(f.points, verts), "facet points = /mesh/facets/vertices")
check(len(f.points) < 3 * nfac, "shared facet points: %d < 3 x %d facets" % (len(f.points), nfac))
conn = f.cells[0].data if f.cells else np.zeros((0, 3), int)
check(same(conn, tri), "facet connectivity = /mesh/facets/triangles")
check(conn.size > 0 and conn.min() == 0 and conn.max() == len(f.points) - 1,
      "triangles index every shared point and no other (0..%d)" % (len(f.points) - 1))
check(len(np.unique(conn)) == len(f.points), "no unused facet point")
check(same(f.cell_data.get("area", [None])[0], area), "facet area = /mesh/facets/area")
check(np.all(area > 0), "projected areas positive")
check(not ({"n", "m", "l", "centroid", "length", "volumes", "area_vector", "tet"} & lean_names),
      "lean mesh.h5 has no facet detail: %s" % sorted(lean_names))
grid = ET.parse(os.path.join(out, "mesh.xdmf")).getroot().find("Domain").find("Grid")
check(grid.get("CollectionType") == "Spatial" and
      {g.get("Name") for g in grid.findall("Grid")} == {"particles", "facets"},
      "mesh.xdmf: Spatial collection of particles and facets for ParaView")

# 2. full detail: the indexed points reproduce the facet centroids
full = os.path.join(TMP, "mesh_full")
run(["mesh", os.path.join(SRC, "scenarios/mesh_cube100.yaml"), "-o", full, "--quiet",
     "--set", "output.mesh_detail=full"], check, "lasr mesh full")
ff = meshio.read(os.path.join(full, "mesh_facets.xdmf"))
with h5py.File(os.path.join(full, "mesh.h5"), "r") as h:
    cen, length, nrm = h["mesh/facets/centroid"][()], h["mesh/facets/length"][()], h["mesh/facets/n"][()]
    nodes = h["mesh/facets/nodes"][()]
    xf = h["mesh/particles/x"][()]
    a0, vols = h["mesh/facets/area_vector"][()], h["mesh/facets/volumes"][()]
tri_pts = ff.points[ff.cells[0].data]  # n_facets x (T, F, E) x 3
T, F, E = tri_pts[:, 0], tri_pts[:, 1], tri_pts[:, 2]
check(np.allclose(tri_pts.mean(axis=1), cen, rtol=1e-12, atol=1e-12 * 100.0),
      "mean of each indexed triangle = facet centroid")
a_tri = 0.5 * np.cross(F - T, E - T)
a_tri *= np.sign(np.sum(a_tri * nrm, axis=1))[:, None]
check(np.allclose(a_tri, a0, rtol=1e-12, atol=1e-12 * np.abs(a0).max()), "area vector from the indexed triangle")


def tet_volume(p0):
    return np.abs(np.einsum("ij,ij->i", T - p0, np.cross(F - p0, E - p0))) / 6.0


check(np.allclose(tet_volume(xf[nodes[:, 0]]), vols[:, 0], rtol=1e-12) and
      np.allclose(tet_volume(xf[nodes[:, 1]]), vols[:, 1], rtol=1e-12),
      "sub-volumes V_i, V_j from the indexed triangle and the nodes")
check(same(ff.points, f.points) and same(ff.cells[0].data, conn), "full and lean share the same triangles")
check(same(ff.cell_data.get("length", [None])[0], length) and same(ff.cell_data.get("normal", [None])[0], nrm),
      "full: length and normal fields in mesh_facets.xdmf")
d = xf[nodes[:, 1]] - xf[nodes[:, 0]]
check(np.allclose(np.linalg.norm(d, axis=1), length, rtol=1e-12), "length = |x_j - x_i| from the lean datasets")
check(np.allclose(d / length[:, None], nrm, rtol=0, atol=1e-12), "n = (x_j - x_i) / length")
check(os.path.getsize(os.path.join(out, "mesh.h5")) < os.path.getsize(os.path.join(full, "mesh.h5")),
      "lean mesh.h5 smaller than full")


# 3. result time series
def check_series(folder, name, n_cells, steps_expected, fields):
    path = os.path.join(folder, name)
    with meshio.xdmf.TimeSeriesReader(path) as r, h5py.File(os.path.join(folder, "result.h5"), "r") as h:
        points, cells = r.read_points_cells()
        facets = "facets" in name
        kind = "triangle" if facets else "vertex"
        check(len(cells) == 1 and cells[0].type == kind and len(cells[0].data) == n_cells,
              "%s: %d %s cells" % (name, len(cells[0].data) if cells else -1, kind))
        want_pts = h["mesh/facets/vertices" if facets else "mesh/particles/x"][()]
        check(same(points, want_pts), "%s: points = result.h5 mesh points" % name)
        check(r.num_steps == steps_expected, "%s: %d steps (want %d)" % (name, r.num_steps, steps_expected))
        steps = sorted(h["steps"].keys())
        k = r.num_steps - 1
        t, pd, cd = r.read_data(k)
        check(abs(t - h["steps"][steps[k]].attrs["t_days"]) < 1e-9, "%s: time of the last step" % name)
        for fl in fields:
            got = cd[fl][0] if facets and fl in cd else pd.get(fl)
            check(got is not None and same(got, h["steps"][steps[k]][fl][()]),
                  "%s: %s of the last step = h5py read" % (name, fl))


coupled = os.path.join(TMP, "coupled")
run(["run", os.path.join(SRC, "tests/regress/data/coupled_small.yaml"), "-o", coupled, "--quiet"], check,
    "coupled run")
sc = summary(coupled)
rows = len(series(coupled)["t_days"])
check_series(coupled, "result_particles.xdmf", sc["n_particles"], rows,
             ("displacement", "rotation", "reaction_degree", "water"))
check_series(coupled, "result_facets.xdmf", sc["n_facets"], rows, ("eigenstrain", "traction"))
mech = os.path.join(TMP, "mech")
run(["run", os.path.join(SRC, "scenarios/free_eigenstrain_prism.yaml"), "-o", mech, "--quiet",
     "--set", "specimen.size_mm=[60,60,90]"], check, "mechanics scene")
smh = summary(mech)
check_series(mech, "result_particles.xdmf", smh["n_particles"], 1, ("displacement", "rotation"))
check_series(mech, "result_facets.xdmf", smh["n_facets"], 1, ("traction", "eigenstrain"))

# 4. the key is declared in the schema tables
r = subprocess.run([LASR, "describe", "output"], capture_output=True, text=True)
check(r.returncode == 0 and "output.mesh_detail" in r.stdout and "full|lean" in r.stdout,
      "lasr describe output lists output.mesh_detail (full|lean)")

check.finish()
