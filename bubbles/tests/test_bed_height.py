"""The bed expansion height (Eq. 31) by both rules at every time, H_0 from the settled
bed and dH = H_bed - H_0, on constructed fields of the quick column (10 x 60 cells of
0.5 mm).  Settled (time 0): dense (eps 0.45) up to 3 mm.  At 0.02 s a slug: dense to
1 mm, gas (0.95) across the column to 3 mm, the lifted bed to 7 mm: 'first' stops in the
slug, 'top' finds the lifted bed's surface.  At 0.04 s: dense to 4 mm, both rules agree.
The crossings are interpolated between row centres (one section per cell row)."""
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
DX = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.005, 11), np.linspace(0, 0.03, 61), [0, DX])
ctr, vol = m.geometry()
row = np.floor(ctr[:, 1] / DX + 1e-9).astype(int)


def field(dense_rows, slug=None):
    eps = np.where(row < dense_rows, 0.45, 1.0)
    if slug:
        eps[(row >= slug[0]) & (row < slug[1])] = 0.95
    return eps


def crossing(r_below, low, high):
    """0.8 between the centres of rows r_below (mean low) and r_below + 1 (mean high)"""
    return (r_below + 0.5 + (0.8 - low) / (high - low)) * DX


H0 = crossing(5, 0.45, 1.0)
expect = {0.02: (crossing(1, 0.45, 0.95), crossing(13, 0.45, 1.0)), 0.04: (crossing(7, 0.45, 1.0),) * 2}

case = fc.workdir("bed_height")
fc.write_mesh(case, m)
fc.write_field(case, 0, "voidfraction", field(6), m)
fc.write_field(case, 0.02, "voidfraction", field(14, slug=(2, 6)), m)
fc.write_field(case, 0.04, "voidfraction", field(8), m)

# the tutorial's way: time 0 (the settled bed) is not analysed, it still gives H_0
r = fc.run(["-case", case, "-quiet", "-noZero"])
res = fc.load(case)
P, A = res["perTime"], res["attrs"]
check(list(P["time"]) == [0.02, 0.04], "times analysed: %s" % list(P["time"]))
check(int(A["bed_bins"]) == 60, "one Eq. (31) section per cell row: %d" % int(A["bed_bins"]))
for i, t in enumerate(P["time"]):
    f, tp = expect[round(t, 2)]
    check(abs(P["H_bed_first"][i] - f) < 1e-12 and abs(P["H_bed_top"][i] - tp) < 1e-12,
          "t %g: H_bed_first %.5g m (expected %.5g), H_bed_top %.5g m (expected %.5g)"
          % (t, P["H_bed_first"][i], f, P["H_bed_top"][i], tp))
    check(P["H_bed"][i] == P["H_bed_first"][i], "t %g: H_bed is the default rule's ('first')" % t)
    check(abs(P["dH"][i] - (P["H_bed"][i] - H0)) < 1e-12, "t %g: dH = H_bed - H_0 = %.5g m" % (t, P["dH"][i]))
check(abs(A["H_0"] - H0) < 1e-12 and abs(A["H_0_first"] - H0) < 1e-12 and abs(A["H_0_top"] - H0) < 1e-12,
      "H_0 %.5g m (expected %.5g) by both rules" % (A["H_0"], H0))
src = A["H_0_source"].decode() if isinstance(A["H_0_source"], bytes) else str(A["H_0_source"])
check("time 0 " in src and "earliest" in src, "H_0 source: %s" % src)
check("H_0 = %.6g m" % H0 in r.stderr and "both rules written" in r.stderr, "H_0 and the rules stated in the log")
rule = A["bed_surface_rule_text"].decode() if isinstance(A["bed_surface_rule_text"], bytes) else str(A["bed_surface_rule_text"])
check(rule.startswith("first") and "paper's rule" in rule, "rule stated in the output: %s" % rule)
lines = open(os.path.join(case, "postProcessing", "bubbles", "bubbles_summary.csv")).read().splitlines()
head = lines[0].split(",")
row1 = dict(zip(head, map(float, lines[1].split(","))))
check(all(k in head for k in ("H_bed", "H_bed_first", "H_bed_top", "H_0", "dH")), "CSV columns H_bed_first, H_bed_top, H_0, dH")
check(abs(row1["H_bed_top"] - expect[0.02][1]) < 1e-9 and abs(row1["H_0"] - H0) < 1e-9
      and abs(row1["dH"] - (expect[0.02][0] - H0)) < 1e-9, "CSV values at 0.02 s")
avg = res["averages"]
check(abs(avg["H_bed_top"][0] - np.mean([e[1] for e in expect.values()])) < 1e-12, "time average of H_bed_top")

# -bedSurface top: H_bed, H_0 and dH by 'top'; both columns still written
fc.run(["-case", case, "-quiet", "-noZero", "-bedSurface", "top"])
res = fc.load(case)
P, A = res["perTime"], res["attrs"]
check(np.allclose(P["H_bed"], P["H_bed_top"], rtol=0, atol=0) and abs(P["H_bed_first"][0] - expect[0.02][0]) < 1e-12,
      "-bedSurface top: H_bed = H_bed_top, H_bed_first still written")
check(abs(P["dH"][0] - (expect[0.02][1] - H0)) < 1e-12, "-bedSurface top: dH %.5g m over H_0 %.5g m" % (P["dH"][0], A["H_0"]))

# -settledTime, -H0
fc.run(["-case", case, "-quiet", "-noZero", "-settledTime", "0.04"])
A = fc.load(case)["attrs"]
check(abs(A["H_0"] - expect[0.04][0]) < 1e-12, "-settledTime 0.04: H_0 %.5g m" % A["H_0"])
fc.run(["-case", case, "-quiet", "-H0", "0.003"])
res = fc.load(case)
check(res["attrs"]["H_0"] == 0.003 and abs(res["perTime"]["dH"][0] - (H0 - 0.003)) < 1e-12, "-H0 0.003: dH at time 0 %.3g m"
      % res["perTime"]["dH"][0])
bad = fc.run(["-case", case, "-quiet", "-settledTime", "0.5"], expect_ok=False)
check(bad.returncode != 0 and "-settledTime 0.5: no time directory" in bad.stderr, "absent -settledTime is an error")

# without a settled field at time 0: the earliest written time, with a note saying so
shutil.rmtree(os.path.join(case, "0"))
r = fc.run(["-case", case, "-quiet"])
A = fc.load(case)["attrs"]
check(abs(A["H_0"] - expect[0.02][0]) < 1e-12 and "H_0 from the voidfraction of time 0.02, the earliest written" in r.stderr,
      "no time 0: H_0 from 0.02 s, and the log says so")
check.done()
