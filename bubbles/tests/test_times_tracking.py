"""Time selection (-time, -latestTime, -noZero), time averages (Eqs. 29-30) with the 95%
interval of the mean (libbfbphysics' estimator: none below 20 effective samples), and
tracking: rise velocity, coalescence and splitting by overlap."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "physics", "python"))
import bfbphysics  # noqa: E402
import foamcase as fc  # noqa: E402

check = fc.Checker()
dx = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.03, 61), np.linspace(0, 0.08, 161), [0, dx])
ctr, vol = m.geometry()
case = fc.workdir("times")
fc.write_mesh(case, m)
V = 0.2   # rise velocity of the discs (m/s): 2 mm = 4 cells per 0.01 s


def field(discs):
    eps = np.where(ctr[:, 1] < 0.06, 0.4, 1.0)
    for cx, cy, r in discs:
        eps[(ctr[:, 0] - cx) ** 2 + (ctr[:, 1] - cy) ** 2 < r * r] = 0.95
    return eps


xa, xb = 0.01025, 0.01925       # on cell centres, so the shapes translate exactly
frames = {
    "0": [],
    "0.01": [(xa, 0.01525, 0.0031), (xb, 0.01525, 0.0031)],
    "0.02": [(xa, 0.01725, 0.0031), (xb, 0.01725, 0.0031)],
    "0.03": [(xa, 0.01925, 0.0031), (xb, 0.01925, 0.0031)],
    "0.04": [(0.01475, 0.02125, 0.0075)],                          # the two merge
    "0.05": [(xa, 0.02525, 0.0035), (xb, 0.02525, 0.0035)],        # and split again
}
for t, d in frames.items():
    fc.write_field(case, t, "voidfraction", field(d), m)


def times(args):
    fc.run(["-case", case, "-quiet"] + args)
    return list(np.round(fc.load(case)["perTime"]["time"], 10))


check(times([]) == [0, 0.01, 0.02, 0.03, 0.04, 0.05], "all times")
check(times(["-noZero"]) == [0.01, 0.02, 0.03, 0.04, 0.05], "-noZero")
check(times(["-latestTime"]) == [0.05], "-latestTime")
check(times(["-time", "0.01:0.03"]) == [0.01, 0.02, 0.03], "-time 0.01:0.03")
check(times(["-time", "0,0.02"]) == [0, 0.02], "-time 0,0.02")
check(times(["-time", "0.035:"]) == [0.04, 0.05], "-time 0.035:")
check(times(["-time", ":0.01", "-noZero"]) == [0.01], "-time :0.01 -noZero")

fc.run(["-case", case, "-quiet"])
r = fc.load(case)
P, B, E = r["perTime"], r["bubbles"], r["events"]
check(list(P["N_b"]) == [0, 2, 2, 2, 1, 2], "N_b per time %s" % list(P["N_b"]))
nb = np.array([0, 2, 2, 2, 1, 2], float)
check(abs(r["averages"]["N_b"][0] - nb.mean()) < 1e-12 and abs(r["averages"]["N_b"][1] - nb.std()) < 1e-12,
      "time average and standard deviation of N_b (Eqs. 29-30)")
ta = bfbphysics.time_average(list(nb))
check(np.isnan(r["averages"]["N_b"][2]) and abs(r["averages"]["N_b"][3] - ta["n_eff"]) < 1e-12,
      "6 times: no interval of the mean (n_eff %.1f < 20), n_eff written" % r["averages"]["N_b"][3])
vb = [np.mean(B["V_gas"][B["time_index"] == i]) if np.any(B["time_index"] == i) else np.nan for i in range(6)]
check(np.allclose(P["V_b"], vb, equal_nan=True), "V_b is the number-averaged bubble volume (Eq. 32)")
# rise velocity of one-to-one matches
sel = (B["time_index"] >= 2) & (B["time_index"] <= 3)
check(np.allclose(B["u_rise"][sel], V, rtol=1e-9), "rise velocity %s = %g m/s" % (B["u_rise"][sel], V))
check(np.all(np.isnan(B["u_rise"][B["time_index"] == 1])), "no rise velocity at the first time of a track")
ta = B["track"][(B["time_index"] >= 1) & (B["time_index"] <= 3) & (B["centre"][:, 0] < 0.015)]
check(len(set(ta)) == 1 and len(ta) == 3, "bubble A keeps one track id over three times")
check(np.allclose(B["u_rise_DH"], 0.711 * np.sqrt(9.81 * B["d_b"])), "Davidson-Harrison velocity 0.711 sqrt(g d_b) beside it")
ev = sorted(zip(np.round(E["time"], 10), E["type"], E["count"]))
check(ev == [(0.04, 1, 2), (0.05, 2, 2)], "events: coalescence at 0.04 and splitting at 0.05: %s" % ev)
check(list(P["coalescences"]) == [0, 0, 0, 0, 1, 0] and list(P["splits"]) == [0, 0, 0, 0, 0, 1], "event counts per time")
fc.run(["-case", case, "-quiet", "-average", "0.01:0.03"])
a = fc.load(case)["averages"]
check(a["N_b"][0] == 2 and a["N_b"][1] == 0, "-average 0.01:0.03 window")
csv = open(os.path.join(case, "postProcessing", "bubbles", "bubbles_summary.csv")).read().splitlines()
check(len(csv) == 7 and csv[0].startswith("time,N_b,V_b"), "CSV summary beside the HDF5 file")
left = [f for f in os.listdir(os.path.join(case, "postProcessing", "bubbles")) if ".tmp" in f]
check(not left, "no temporary files left behind")
# 40 times of 0-3 bubbles: the interval of the mean, from the estimator of libbfbphysics
many = fc.workdir("timesMany")
fc.write_mesh(many, m)
counts = np.random.default_rng(3).integers(0, 4, 40)
places = [(0.0055, 0.015), (0.0155, 0.025), (0.0245, 0.035)]
for i, n in enumerate(counts):
    fc.write_field(many, "%g" % (0.01 * (i + 1)), "voidfraction",
                   field([(x, y, 0.0025) for x, y in places[:n]]), m)
fc.run(["-case", many, "-quiet"])
rows = {line.split(",")[0]: line.split(",") for line in
        open(os.path.join(many, "postProcessing", "bubbles", "bubbles_averages.csv")).read().splitlines()}
expect = bfbphysics.time_average([float(c) for c in counts])
got = [float(v) for v in rows["N_b"][2:7]]
check(rows["quantity"][2:7] == ["mean", "std", "ci95", "n_eff", "n_times"]
      and abs(got[0] - counts.mean()) < 1e-9 and abs(got[2] - expect["ci95"]) < 1e-9 * expect["ci95"]
      and abs(got[3] - expect["n_eff"]) < 1e-9 * expect["n_eff"] and got[4] == 40 and expect["n_eff"] >= 20,
      "40 times of 0-3 bubbles: N_b %.4g +- %.3g (n_eff %.1f), the estimator's interval"
      % (got[0], got[2], got[3]))
# progress line
rr = fc.run(["-case", case])
check("[6/6] time 0.05" in rr.stderr, "progress line printed")
check.done()
