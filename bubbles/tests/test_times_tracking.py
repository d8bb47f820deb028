"""Time selection (-time, -latestTime, -noZero), time averages (Eqs. 29-30),
and tracking: rise velocity, coalescence and splitting by overlap."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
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
# progress line
rr = fc.run(["-case", case])
check("[6/6] time 0.05" in rr.stderr, "progress line printed")
check.done()
