"""Real solver output: Debian's twoPhaseEulerFoam laminar/fluidisedBed tutorial
(package openfoam-examples), with two gas voids added by setFields so that
bubbles are present from the start, run to 0.2 s (about a minute on one core).
bfbBubbles' bubbles must agree with an independent labelling of the same
alpha.air field (scipy.ndimage.label on the 30 x 200 structured cell array,
the same connectivity, outlet-touching regions removed), and their volumes and
centres with OpenFOAM's own cell volumes and centres (postProcess
-func writeCellVolumes / writeCellCentres)."""
import glob
import gzip
import os
import re
import shutil
import subprocess
import sys

import numpy as np
from scipy import ndimage

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
tut = sys.argv[1]
case = fc.workdir("openfoam_fluidisedBed")
shutil.rmtree(case)
shutil.copytree(tut, case)
# Debian compresses some example files; OpenFOAM reads .gz too, but setFields
# must start from the .orig field as the tutorial's Allrun does.
for g in glob.glob(os.path.join(case, "*", "*.gz")):
    if os.path.exists(g[:-3] + ".orig"):
        os.remove(g)
    else:
        with gzip.open(g, "rb") as f, open(g[:-3], "wb") as o:
            o.write(f.read())
        os.remove(g)
for orig in glob.glob(os.path.join(case, "0", "*.orig")):
    shutil.copy(orig, orig[:-5])

cd = os.path.join(case, "system", "controlDict")
t = open(cd).read()
t = re.sub(r"\nendTime\s+[^;]+;", "\nendTime         0.2;", t)
t = re.sub(r"\nwriteInterval\s+[^;]+;", "\nwriteInterval   0.04;", t)
t = t[: t.index("\nfunctions")] + "\n" if "\nfunctions" in t else t
open(cd, "w").write(t)
sf = os.path.join(case, "system", "setFieldsDict")
t = open(sf).read()
voids = ""
for x, y, r in ((0.05, 0.15, 0.025), (0.10, 0.32, 0.03)):
    voids += """    cylinderToCell
    {
        p1 (%g %g -0.1);
        p2 (%g %g 0.1);
        radius %g;
        fieldValues
        (
            volScalarFieldValue alpha.air 1
            volScalarFieldValue alpha.particles 0
        );
    }
""" % (x, y, x, y, r)
i = t.rindex(");")
t = t[:i] + voids + t[i:]
open(sf, "w").write(t)

bashrc = "/work/main/etc/bashrc" if os.path.exists("/work/main/etc/bashrc") else "/usr/share/openfoam/etc/bashrc"


def foam(cmd, log):
    r = subprocess.run(["bash", "-c", "source %s >/dev/null 2>&1; cd '%s' && %s > %s 2>&1" % (bashrc, case, cmd, log)])
    if r.returncode != 0:
        print(open(os.path.join(case, log)).read()[-3000:])
        raise SystemExit("%s failed" % cmd)


foam("blockMesh", "log.blockMesh")
foam("setFields", "log.setFields")
foam("twoPhaseEulerFoam", "log.twoPhaseEulerFoam")
foam("postProcess -func writeCellCentres -time 0", "log.writeCellCentres")
foam("postProcess -func writeCellVolumes -time 0", "log.writeCellVolumes")


def read_internal(path, ncomp=1):
    txt = open(path).read()
    i = txt.index("internalField")
    s = txt[i:]
    if s.split()[1] == "uniform":
        raise SystemExit("unexpected uniform field " + path)
    body = s.split("(", 1)[1]
    n = int(s.split(">", 1)[1].split("(", 1)[0])
    vals = np.array(body.replace("(", " ").replace(")", " ").split()[: n * ncomp], float)
    return vals.reshape(n, ncomp) if ncomp > 1 else vals


C = read_internal(os.path.join(case, "0", "C"), 3)
V = read_internal(os.path.join(case, "0", "V"))
nx, ny = 30, 200
times = sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"), key=float)
check(len(times) == 5, "solver wrote %d times" % len(times))

for conn, structure in (([], ndimage.generate_binary_structure(2, 1)), (["-vertexConnectivity"], np.ones((3, 3), int))):
    name = "vertex" if conn else "face"
    out = os.path.join(case, "postProcessing", "bubbles_" + name)
    fc.run(["-case", case, "-quiet", "-field", "alpha.air", "-noZero", "-writeLabels", "-output", out] + conn)
    res = fc.load(case, out)
    lp = res["attrs"]["labelling"]
    lp = lp.decode() if isinstance(lp, bytes) else str(lp)
    check(lp.startswith("structured %dx%dx1" % (nx, ny)), "%s: the blockMesh mesh is labelled as a structured grid ('%s')" % (name, lp))
    B = res["bubbles"]
    total = 0
    for ti, tname in enumerate(times):
        a = read_internal(os.path.join(case, tname, "alpha.air"))
        lab = fc.read_label_field(os.path.join(case, tname, "bubbleLabel"))
        grid = (a > 0.8).reshape(ny, nx)            # blockMesh: x fastest, then y
        L, n = ndimage.label(grid, structure=structure)
        L = L.ravel()
        top = set(L.reshape(ny, nx)[-1][L.reshape(ny, nx)[-1] > 0])   # regions touching the outlet row
        ref = [np.nonzero(L == k)[0] for k in range(1, n + 1) if k not in top]
        ours = [np.nonzero(lab == k)[0] for k in range(lab.max() + 1)]
        same = sorted(map(tuple, ref)) == sorted(map(tuple, ours))
        check(same, "%s, t=%s: %d bubbles, identical cell sets to scipy.ndimage.label (%d)" % (name, tname, len(ours), len(ref)))
        sel = B["time_index"] == ti
        ok = True
        for cells in ref:
            vg = (V[cells] * a[cells]).sum()
            cen = C[cells].mean(0)
            k = np.nonzero(sel & (B["n_cells"] == len(cells)))[0]
            match = [j for j in k if abs(B["V_gas"][j] - vg) <= 1e-9 * vg and np.allclose(B["centre"][j], cen, rtol=0, atol=1e-12)]
            ok &= len(match) == 1
        check(ok, "%s, t=%s: volumes and centres agree with OpenFOAM's V and C" % (name, tname))
        total += len(ref)
    check(total > 0, "%s: %d bubbles in total over the run" % (name, total))

# Geometry on an unstructured mesh: the prism mesh of test_synthetic, checked by
# OpenFOAM's checkMesh, with a disc of gas whose volume and centre must match
# OpenFOAM's own V and C.
from scipy.spatial import Delaunay  # noqa: E402
rng = np.random.default_rng(11)
h = 1e-3
gx, gy = np.meshgrid(np.arange(0, 0.03 + h / 2, h), np.arange(0, 0.05 + h / 2, h), indexing="ij")
p2 = np.c_[gx.ravel(), gy.ravel()]
inner = (p2[:, 0] > 1e-9) & (p2[:, 0] < 0.03 - 1e-9) & (p2[:, 1] > 1e-9) & (p2[:, 1] < 0.05 - 1e-9)
p2[inner] += rng.uniform(-0.3 * h, 0.3 * h, (inner.sum(), 2))
m = fc.prism_mesh(p2, Delaunay(p2).simplices, 0, h)
case = fc.workdir("openfoam_prisms")
fc.write_mesh(case, m)
fc.write_controldict(case)
ctr, vol = m.geometry()
eps = np.where(ctr[:, 1] < 0.04, 0.4, 1.0)
disc = (ctr[:, 0] - 0.015) ** 2 + (ctr[:, 1] - 0.02) ** 2 < 0.006 ** 2
eps[disc] = 0.9
fc.write_field(case, 0, "voidfraction", eps, m)
foam("checkMesh", "log.checkMesh")
check("Mesh OK." in open(os.path.join(case, "log.checkMesh")).read(), "checkMesh accepts the unstructured prism mesh")
foam("postProcess -func writeCellCentres -time 0", "log.writeCellCentres")
foam("postProcess -func writeCellVolumes -time 0", "log.writeCellVolumes")
C = read_internal(os.path.join(case, "0", "C"), 3)
V = read_internal(os.path.join(case, "0", "V"))
fc.run(["-case", case, "-quiet"])
B = fc.load(case)["bubbles"]
vg = (V[disc] * eps[disc]).sum()
check(len(B["V_gas"]) == 1 and abs(B["V_gas"][0] - vg) < 1e-9 * vg, "prisms: bubble gas volume %.9g = OpenFOAM %.9g" % (B["V_gas"][0], vg))
cg = (V[disc, None] * eps[disc, None] * C[disc]).sum(0) / vg
check(np.allclose(B["centre_gas"][0], cg, rtol=0, atol=1e-9), "prisms: gas-weighted centre agrees with OpenFOAM's C")
check.done()
