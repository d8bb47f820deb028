"""Synthetic gas-fraction fields with known bubbles (discs, spheres) on uniform,
graded and unstructured meshes: count, volume (1%), centroid (half a cell),
freeboard exclusion rules, vertex against face connectivity, bed height."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
EPS_BED, EPS_IN, SURFACE = 0.4, 0.95, 0.07


def bed_field(ctr, discs, dim=2):
    """Bed eps 0.4 below SURFACE, freeboard 1 above; eps 0.95 in discs (or spheres)."""
    eps = np.where(ctr[:, 1] < SURFACE, EPS_BED, 1.0)
    inside = np.zeros(len(ctr), bool)
    for (cx, cy, cz, r) in discs:
        d2 = (ctr[:, 0] - cx) ** 2 + (ctr[:, 1] - cy) ** 2
        if dim == 3:
            d2 = d2 + (ctr[:, 2] - cz) ** 2
        inside |= d2 < r * r
    eps[inside] = EPS_IN
    return eps


def run_case(name, mesh, discs, dim, cell, extra_disc=None, tol_vol=0.01):
    case = fc.workdir(name)
    fc.write_mesh(case, mesh)
    ctr, vol = mesh.geometry()
    allds = discs + ([extra_disc] if extra_disc else [])
    eps = bed_field(ctr, allds, dim)
    fc.write_field(case, 0, "voidfraction", eps, mesh)
    fc.run(["-case", case, "-quiet"])
    res = fc.load(case)
    lp = res["attrs"]["labelling"]
    lp = lp.decode() if isinstance(lp, bytes) else str(lp)
    # hexahedral blocks are recognised as structured grids (labelled by row runs), the prism mesh is not
    check(lp.startswith("general" if name.startswith("unstructured") else "structured"), "%s: labelling path '%s'" % (name, lp))
    B = res["bubbles"]
    nb = len(B["d_b"])
    check(nb == len(discs), "%s: %d bubbles found, %d expected (erupting one merged with the freeboard and excluded)" % (name, nb, len(discs)))
    dz = mesh.points[:, 2].max() - mesh.points[:, 2].min()
    for (cx, cy, cz, r) in discs:
        # the bubble nearest to this disc
        k = int(np.argmin((B["centre"][:, 0] - cx) ** 2 + (B["centre"][:, 1] - cy) ** 2))
        exact = (np.pi * r * r * dz if dim == 2 else 4 / 3 * np.pi * r ** 3) * EPS_IN
        rel = abs(B["V_gas"][k] - exact) / exact
        check(rel < tol_vol, "%s: disc at (%g,%g) gas volume %.6g vs %.6g (rel %.2e < %g)" % (name, cx, cy, B["V_gas"][k], exact, rel, tol_vol))
        d2 = (ctr[:, 0] - cx) ** 2 + (ctr[:, 1] - cy) ** 2 + ((ctr[:, 2] - cz) ** 2 if dim == 3 else 0)
        sel = d2 < r * r
        disc_sum = (vol[sel] * eps[sel]).sum()
        check(abs(B["V_gas"][k] - disc_sum) < 1e-9 * disc_sum, "%s: gas volume equals sum V eps over the disc cells" % name)
        check(B["n_cells"][k] == sel.sum(), "%s: %d cells (expected %d)" % (name, B["n_cells"][k], sel.sum()))
        want = np.array([cx, cy] + ([cz] if dim == 3 else []))
        got = B["centre"][k][: len(want)]
        err = np.abs(got - want).max()
        check(err < 0.5 * cell, "%s: centroid (Eq. 26) off by %.3g m < half a cell %.3g" % (name, err, 0.5 * cell))
        errg = np.abs(B["centre_gas"][k][: len(want)] - want).max()
        check(errg < 0.5 * cell, "%s: gas-weighted centre off by %.3g m" % (name, errg))
        # Eq. (25): A_b = sum A_cell eps with A_cell = dx dy
        if dim == 2:
            check(abs(B["A_b"][k] - B["V_gas"][k] / dz) < 1e-9 * B["A_b"][k], "%s: A_b = V_gas / depth in a one-cell-thick bed" % name)
            check(abs(B["d_b"][k] - np.sqrt(4 * B["A_b"][k] / np.pi)) < 1e-12, "%s: d_b = sqrt(4 A_b / pi) (Eq. 24)" % name)
        else:
            check(abs(B["d_eq"][k] - 2 * r * EPS_IN ** (1 / 3)) < 0.01 * 2 * r, "%s: volume-equivalent diameter %.4g ~ %.4g" % (name, B["d_eq"][k], 2 * r * EPS_IN ** (1 / 3)))
        check(abs(B["eps_mean"][k] - EPS_IN) < 1e-12 and abs(B["eps_min"][k] - EPS_IN) < 1e-12, "%s: mean/min eps" % name)
        check(abs(B["aspect_ratio"][k] - 1) < 0.25, "%s: aspect ratio %.3f ~ 1" % (name, B["aspect_ratio"][k]))
    hb = res["perTime"]["H_bed"][0]
    check(abs(hb - SURFACE) < 1.5 * cell, "%s: bed expansion height %.5g ~ %.5g (Eq. 31)" % (name, hb, SURFACE))
    return case, res


# --- 2-D uniform ------------------------------------------------------------
dx = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.06, 121), np.linspace(0, 0.1, 201), [0, dx])
discs = [(0.02, 0.02, 0, 0.008), (0.042, 0.045, 0, 0.007)]
erupt = (0.03, 0.068, 0, 0.004)     # crosses the bed surface: joins the freeboard
case, res = run_case("uniform2d", m, discs, 2, dx, erupt)
# freeboard rules
fc.run(["-case", case, "-quiet", "-freeboard", "none"])
r = fc.load(case)
check(len(r["bubbles"]["d_b"]) == 3, "uniform2d: -freeboard none keeps the freeboard as a third region (%d)" % len(r["bubbles"]["d_b"]))
fc.run(["-case", case, "-quiet", "-freeboard", "height"])
r = fc.load(case)
check(len(r["bubbles"]["d_b"]) == 2, "uniform2d: -freeboard height excludes the region above the bed (%d)" % len(r["bubbles"]["d_b"]))
check(r["perTime"]["n_freeboard"][0] == 1, "uniform2d: one region excluded as freeboard")
bad = fc.run(["-case", case, "-quiet", "-outletPatch", "top"], expect_ok=False)
check(bad.returncode != 0 and "outlet patch 'top' not found" in bad.stderr, "uniform2d: unknown outlet patch is a clear error")
# bed surface rules: a gas slug across the whole width at y 0.030-0.034
ctr_u = m.geometry()[0]
eps = bed_field(ctr_u, discs, 2)
eps[(ctr_u[:, 1] > 0.030) & (ctr_u[:, 1] < 0.034)] = 0.95
fc.write_field(case, 0, "voidfraction", eps, m)
fc.run(["-case", case, "-quiet"])
hb_first = fc.load(case)["perTime"]["H_bed"][0]
fc.run(["-case", case, "-quiet", "-bedSurface", "top"])
r = fc.load(case)
hb_top = r["perTime"]["H_bed"][0]
check(abs(hb_first - 0.030) < 1e-3 and abs(hb_top - SURFACE) < 1e-3,
      "uniform2d: with a slug in the bed, H_bed %.4f (first, the paper's rule) and %.4f (-bedSurface top)" % (hb_first, hb_top))
check(r["attrs"]["bed_surface_rule"] in (b"top", "top"), "bed surface rule recorded")
# wall contact: a disc touching the left wall
eps = bed_field(m.geometry()[0], [(0.004, 0.03, 0, 0.005)], 2)
fc.write_field(case, 0, "voidfraction", eps, m)
fc.run(["-case", case, "-quiet"])
r = fc.load(case)
check(len(r["bubbles"]["wall_contact"]) == 1 and r["bubbles"]["wall_contact"][0] == 1, "uniform2d: wall-contact flag set for a disc at the wall")

# --- 2-D graded -------------------------------------------------------------
xs = np.cumsum(np.r_[0, 1.02 ** np.arange(100)]); xs *= 0.06 / xs[-1]
ys = np.cumsum(np.r_[0, 0.985 ** np.arange(180)]); ys *= 0.1 / ys[-1]
m = fc.hex_mesh(xs, ys, [0, dx])
cell = max(np.diff(xs).max(), np.diff(ys).max())
run_case("graded2d", m, [(0.02, 0.02, 0, 0.008), (0.042, 0.045, 0, 0.008)], 2, cell, erupt)

# --- 2-D unstructured (triangular prisms) -------------------------------------
from scipy.spatial import Delaunay  # noqa: E402
rng = np.random.default_rng(7)
h = 0.5e-3
gx, gy = np.meshgrid(np.arange(0, 0.06 + h / 2, h), np.arange(0, 0.1 + h / 2, h), indexing="ij")
p2 = np.c_[gx.ravel(), gy.ravel()]
interior = (p2[:, 0] > 1e-9) & (p2[:, 0] < 0.06 - 1e-9) & (p2[:, 1] > 1e-9) & (p2[:, 1] < 0.1 - 1e-9)
p2[interior] += rng.uniform(-0.3 * h, 0.3 * h, (interior.sum(), 2))
tri = Delaunay(p2).simplices
m = fc.prism_mesh(p2, tri, 0, dx)
run_case("unstructured2d", m, [(0.02, 0.02, 0, 0.008), (0.042, 0.045, 0, 0.008)], 2, h, erupt)

# --- 3-D uniform and graded spheres -----------------------------------------
d3 = 1e-3
m = fc.hex_mesh(np.linspace(0, 0.04, 41), np.linspace(0, 0.1, 101), np.linspace(0, 0.04, 41))
spheres = [(0.02, 0.025, 0.02, 0.012), (0.0195, 0.052, 0.0205, 0.0115)]
run_case("uniform3d", m, spheres, 3, d3, (0.02, 0.07, 0.02, 0.005), tol_vol=0.01)
zs = np.cumsum(np.r_[0, 1.03 ** np.arange(40)]); zs *= 0.04 / zs[-1]
m = fc.hex_mesh(np.linspace(0, 0.04, 41), np.linspace(0, 0.1, 101), zs)
run_case("graded3d", m, spheres, 3, np.diff(zs).max(), None, tol_vol=0.01)

# --- vertex against face connectivity -----------------------------------------
m = fc.hex_mesh(np.linspace(0, 0.02, 21), np.linspace(0, 0.02, 21), [0, 1e-3])
ctr, _ = m.geometry()
eps = np.full(m.ncells, 0.4)
ij = np.floor(ctr[:, :2] / 1e-3).astype(int)
sq1 = (ij[:, 0] >= 4) & (ij[:, 0] < 8) & (ij[:, 1] >= 4) & (ij[:, 1] < 8)
sq2 = (ij[:, 0] >= 8) & (ij[:, 0] < 12) & (ij[:, 1] >= 8) & (ij[:, 1] < 12)   # touches sq1 at one corner
eps[sq1 | sq2] = 0.9
case = fc.workdir("connectivity")
fc.write_mesh(case, m)
fc.write_field(case, 0, "voidfraction", eps, m)
fc.run(["-case", case, "-quiet"])
check(len(fc.load(case)["bubbles"]["d_b"]) == 2, "connectivity: two squares meeting at a corner are 2 bubbles with face connectivity")
fc.run(["-case", case, "-quiet", "-vertexConnectivity"])
r = fc.load(case)
check(len(r["bubbles"]["d_b"]) == 1 and r["bubbles"]["n_cells"][0] == 32, "connectivity: ... and 1 bubble of 32 cells with -vertexConnectivity")
check(r["attrs"]["connectivity"] in (b"vertex", "vertex"), "connectivity attribute recorded")
# 3-D: cubes sharing only an edge
m = fc.hex_mesh(np.linspace(0, 0.012, 13), np.linspace(0, 0.012, 13), np.linspace(0, 0.012, 13))
ctr, _ = m.geometry()
ijk = np.floor(ctr / 1e-3).astype(int)
c1 = np.all((ijk >= 2) & (ijk < 5), 1)
c2 = (ijk[:, 0] >= 5) & (ijk[:, 0] < 8) & (ijk[:, 1] >= 5) & (ijk[:, 1] < 8) & (ijk[:, 2] >= 2) & (ijk[:, 2] < 5)
c3 = np.all((ijk >= 8) & (ijk < 10), 1) & False
eps = np.where(c1 | c2 | c3, 0.9, 0.4)
case = fc.workdir("connectivity3d")
fc.write_mesh(case, m)
fc.write_field(case, 0, "voidfraction", eps, m)
fc.run(["-case", case, "-quiet"])
check(len(fc.load(case)["bubbles"]["d_b"]) == 2, "connectivity3d: cubes sharing an edge are 2 bubbles (face)")
fc.run(["-case", case, "-quiet", "-vertexConnectivity"])
check(len(fc.load(case)["bubbles"]["d_b"]) == 1, "connectivity3d: ... 1 bubble (vertex)")
check.done()
