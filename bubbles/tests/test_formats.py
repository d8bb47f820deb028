"""The same mesh and fields written as ASCII, binary and gzip (and faceList
against faceCompactList, and a uniform field) give identical results."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
dx = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.03, 61), np.linspace(0, 0.06, 121), [0, dx])
ctr, vol = m.geometry()
rng = np.random.default_rng(3)
eps = np.where(ctr[:, 1] < 0.04, 0.4, 1.0) + rng.uniform(0, 1e-3, m.ncells)   # digits that must survive
for cx, cy, r in ((0.01, 0.01, 0.004), (0.02, 0.025, 0.005), (0.008, 0.03, 0.003)):
    eps[(ctr[:, 0] - cx) ** 2 + (ctr[:, 1] - cy) ** 2 < r * r] = 0.93 + rng.uniform(0, 0.01)
eps = np.minimum(eps, 1.0)
T = 673 + 20 * ctr[:, 1] / 0.06 + rng.normal(0, 1, m.ncells)
Y = {s: rng.uniform(0, 1, m.ncells) for s in ("CO", "H2")}
U = np.c_[np.zeros(m.ncells), 0.1 * eps, np.zeros(m.ncells)]

variants = {
    "ascii": dict(binary=False, gz=False, compact=False),
    "ascii_compact": dict(binary=False, gz=False, compact=True),
    "binary": dict(binary=True, gz=False, compact=True),
    "ascii_gz": dict(binary=False, gz=True, compact=False),
    "binary_gz": dict(binary=True, gz=True, compact=True),
}
results = {}
for name, kw in variants.items():
    case = fc.workdir("formats_" + name)
    fc.write_mesh(case, m, binary=kw["binary"], gz=kw["gz"], compact=kw["compact"])
    for t in ("0.1", "0.2"):
        fc.write_field(case, t, "voidfraction", eps, m, binary=kw["binary"], gz=kw["gz"])
        fc.write_field(case, t, "T", T, m, binary=kw["binary"], gz=kw["gz"])
        fc.write_field(case, t, "U", U, m, binary=kw["binary"], gz=kw["gz"], vector=True)
        for s, v in Y.items():
            fc.write_field(case, t, s, v, m, binary=kw["binary"], gz=kw["gz"])
    fc.run(["-case", case, "-quiet"])
    results[name] = fc.load(case)
    check(len(results[name]["bubbles"]["d_b"]) == 6, "%s: 3 bubbles at each of 2 times" % name)

ref = results["ascii"]
for name, res in results.items():
    same = True
    for g in ("bubbles", "perTime", "profiles", "averages"):
        for k, v in ref[g].items():
            if k == "elapsed":          # wall time of each time directory
                continue
            w = res[g][k]
            if not (np.shape(v) == np.shape(w) and np.array_equal(np.asarray(v), np.asarray(w), equal_nan=True)):
                same = False
                print("   differs: %s/%s" % (g, k))
    check(same, "%s: results identical to ASCII" % name)

# the gas-volume-weighted temperature and mass fractions are those of the cells
B = ref["bubbles"]
k = int(np.argmin((B["centre"][:, 0] - 0.02) ** 2 + (B["centre"][:, 1] - 0.025) ** 2))
sel = ((ctr[:, 0] - 0.02) ** 2 + (ctr[:, 1] - 0.025) ** 2 < 0.005 ** 2)
w = vol[sel] * eps[sel]
check(abs(B["T"][k] - (w * T[sel]).sum() / w.sum()) < 1e-9, "bubble T is the gas-volume-weighted mean")
check(abs(B["Y_CO"][k] - (w * Y["CO"][sel]).sum() / w.sum()) < 1e-12, "bubble Y_CO is the gas-volume-weighted mean")
check(np.all(np.isnan(B["Y_CH4"])), "absent species (CH4) are NaN")

# uniform field: no bubble where eps is uniform 0.5, one region where uniform 0.95 (the whole domain)
case = fc.workdir("formats_uniform")
fc.write_mesh(case, m)
fc.write_field(case, 0, "voidfraction", None, m, uniform=0.5)
fc.write_field(case, 1, "voidfraction", None, m, uniform=0.95)
fc.run(["-case", case, "-quiet", "-freeboard", "none"])
r = fc.load(case)
check(list(r["perTime"]["N_b"]) == [0, 1], "uniform fields: 0 bubbles at eps 0.5, 1 at eps 0.95")
check(abs(r["bubbles"]["V_gas"][0] - 0.95 * vol.sum()) < 1e-12 * vol.sum(), "uniform field: gas volume 0.95 V")

# -solidField: alpha.particles = 1 - eps gives the same bubbles
case = fc.workdir("formats_solid")
fc.write_mesh(case, m)
fc.write_field(case, 0, "alpha.particles", 1 - eps, m)
fc.write_field(case, 0, "alpha.air", eps, m)
fc.run(["-case", case, "-quiet", "-solidField", "alpha.particles"])
a = fc.load(case)["bubbles"]
fc.run(["-case", case, "-quiet", "-field", "alpha.air"])
b = fc.load(case)["bubbles"]
check(np.array_equal(a["n_cells"], b["n_cells"]) and np.allclose(a["V_gas"], b["V_gas"], rtol=1e-12),
      "-solidField alpha.particles equals -field alpha.air")
check.done()
