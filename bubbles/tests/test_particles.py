"""Particle phase analysis on a constructed particles.h5 (issue 5 format) with
known answers: classification by the solid holdup of the particle's cell,
proportions, number-averaged Re_p and Nu_p per phase (Table 5), heat transfer
against solid holdup (Fig. 13); absent and corrupt files."""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
m = fc.hex_mesh(np.linspace(0, 0.01, 11), np.linspace(0, 0.02, 21), [0, 1e-3])
n = m.ncells
es = np.array([0.12, 0.32, 0.52])[np.arange(n) % 3]        # BP, IP, EP cells in turn
eps = 1 - es
case = fc.workdir("particles")
fc.write_mesh(case, m)
fc.write_field(case, "0.1", "voidfraction", eps, m)
fc.write_field(case, "0.2", "voidfraction", eps, m)


def write_particles(path, cells, Re, Nu, q, drop=None, time=0.1):
    fc.write_particles(path, cells, Re, Nu, q, eps[np.clip(cells, 0, n - 1)], drop=drop, time=time)


rng = np.random.default_rng(5)
N = 600
cells = rng.integers(0, n, N)
phase = cells % 3
Re = rng.uniform(0, 2, N)
Nu = 2 + rng.uniform(0, 1, N)
q = [rng.normal(0, 1e-4, N) for _ in range(4)]
write_particles(os.path.join(case, "0.1", "particles.h5"), cells, Re, Nu, q)
r = fc.run(["-case", case, "-quiet", "-freeboard", "none"])
res = fc.load(case)
p = res["particles"]
check(list(p["n"]) == [N, -1], "particle counts per time (-1: file absent): %s" % list(p["n"]))
for k, name in enumerate(("BP", "IP", "EP")):
    sel = phase == k
    check(p["n_" + name][0] == sel.sum(), "%s: %d particles" % (name, sel.sum()))
    check(abs(p["fraction_" + name][0] - sel.mean()) < 1e-12, "%s: proportion %.4f" % (name, sel.mean()))
    check(abs(p["Re_p_" + name][0] - Re[sel].mean()) < 1e-12, "%s: mean Re_p" % name)
    check(abs(p["Nu_p_" + name][0] - Nu[sel].mean()) < 1e-12, "%s: mean Nu_p" % name)
    # the time averages over the times that have particles (one here: no interval)
    av = res["averages"]
    check(all(abs(av[q + name][0] - p[q + name][0]) < 1e-12 and np.isnan(av[q + name][2])
              for q in ("fraction_", "Re_p_", "Nu_p_")),
          "%s: time averages of the proportion, Re_p and Nu_p (one time with particles: no interval)" % name)
h = p["heat_vs_holdup"] if "heat_vs_holdup" in p else None
import h5py as _h  # noqa: E402
with _h.File(os.path.join(case, "postProcessing", "bubbles", "bubbles.h5"), "r") as f:
    hv = {k: f["particles/heat_vs_holdup"][k][()] for k in f["particles/heat_vs_holdup"]}
qt = q[0] + q[1] + q[2] + q[3]
for k, e in enumerate((0.12, 0.32, 0.52)):
    b = int(np.floor(e / 0.05))
    sel = phase == k
    check(hv["count"][b] == sel.sum() and abs(hv["q_total"][b] - qt[sel].mean()) < 1e-15,
          "heat transfer at eps_s %.2f: mean q_total %.3e W" % (e, qt[sel].mean()))
check("particles.h5 absent in 1 of 2 times" in r.stderr, "absent file reported: %s" % r.stderr.strip())

# phase thresholds are settable: with 0.35/0.45 the 0.3 cells become bubble phase
fc.run(["-case", case, "-quiet", "-freeboard", "none", "-phaseThresholds", "0.35", "0.45"])
p = fc.load(case)["particles"]
check(p["n_BP"][0] == (phase <= 1).sum() and p["n_IP"][0] == 0, "-phaseThresholds 0.35 0.45")

# no particle files at all
case2 = fc.workdir("particles_none")
fc.write_mesh(case2, m)
fc.write_field(case2, "0.1", "voidfraction", eps, m)
r = fc.run(["-case", case2, "-freeboard", "none"])
check("no particles.h5 in the selected times: particle phase analysis skipped" in r.stderr, "no particles.h5: said so and skipped")
check("particles" not in fc.load(case2), "no particles group without particle files")

# particles outside the mesh (cell -1, as bfb_particles_h5_write marks them) are
# skipped and counted; the others are analysed as before
case3 = fc.workdir("particles_outside")
fc.write_mesh(case3, m)
fc.write_field(case3, "0.1", "voidfraction", eps, m)
out = np.zeros(N, bool); out[[0, 7, 100, N - 1]] = True
cells_out = np.where(out, -1, cells)
write_particles(os.path.join(case3, "0.1", "particles.h5"), cells_out, Re, Nu, q)
r = fc.run(["-case", case3, "-quiet", "-freeboard", "none"])
p = fc.load(case3)["particles"]
check(list(p["n"]) == [N - 4] and list(p["n_outside"]) == [4],
      "cell -1: %s analysed, %s outside" % (list(p["n"]), list(p["n_outside"])))
check("4 particle record(s) with cell -1 (outside the mesh) skipped" in r.stderr, "outside particles reported: %s" % r.stderr.strip())
for k, name in enumerate(("BP", "IP", "EP")):
    sel = (phase == k) & ~out
    check(p["n_" + name][0] == sel.sum() and abs(p["Re_p_" + name][0] - Re[sel].mean()) < 1e-12
          and abs(p["Nu_p_" + name][0] - Nu[sel].mean()) < 1e-12, "cell -1 skipped: %s counts and means" % name)
bad = cells.copy(); bad[5] = -2
write_particles(os.path.join(case3, "0.1", "particles.h5"), bad, Re, Nu, q)
r = fc.run(["-case", case3, "-quiet", "-freeboard", "none"], expect_ok=False)
check(r.returncode == 1 and "particle 5 has cell -2 outside the mesh" in r.stderr, "cell -2 still an error: %s" % r.stderr.strip())

# corrupt files
bad = cells.copy(); bad[3] = n + 5
write_particles(os.path.join(case2, "0.1", "particles.h5"), bad, Re, Nu, q)
r = fc.run(["-case", case2, "-quiet", "-freeboard", "none"], expect_ok=False)
check(r.returncode == 1 and "particle 3 has cell %d outside the mesh" % (n + 5) in r.stderr, "cell out of range: %s" % r.stderr.strip())
write_particles(os.path.join(case2, "0.1", "particles.h5"), cells, Re, Nu, q, drop="Nu_p")
r = fc.run(["-case", case2, "-quiet", "-freeboard", "none"], expect_ok=False)
check(r.returncode == 1 and "dataset 'Nu_p' missing" in r.stderr, "missing dataset: %s" % r.stderr.strip())
open(os.path.join(case2, "0.1", "particles.h5"), "wb").write(b"not hdf5")
r = fc.run(["-case", case2, "-quiet", "-freeboard", "none"], expect_ok=False)
check(r.returncode == 1 and "not a readable HDF5 file" in r.stderr, "not HDF5: %s" % r.stderr.strip())
check.done()
