"""bfbBubbles -plot writes the PNG plots (N_b/V_b against time, d_b(h) against
the correlations, phase histogram, rise velocity, particles)."""
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
src = os.path.join(os.environ.get("BFB_BUBBLES_WORK", "/tmp/bfbbubbles-tests"), "times")
dx = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.03, 61), np.linspace(0, 0.08, 161), [0, dx])
ctr, vol = m.geometry()
case = fc.workdir("plot")
fc.write_mesh(case, m)
for i, t in enumerate(("0.01", "0.02", "0.03")):
    eps = np.where(ctr[:, 1] < 0.06, 0.4, 1.0)
    for cx, cy, r in ((0.01, 0.01 + 0.002 * i, 0.003), (0.02, 0.03 + 0.002 * i, 0.004)):
        eps[(ctr[:, 0] - cx) ** 2 + (ctr[:, 1] - cy) ** 2 < r * r] = 0.95
    fc.write_field(case, t, "voidfraction", eps, m)
out = os.path.join(case, "plots")
fc.run(["-case", case, "-quiet", "-plot", "-output", out, "-U", "0.165",
        "-dp", "125e-6", "-rhop", "1680", "-rhog", "0.35", "-mug", "3.2e-5"])
for name in ("bubbles_Nb_Vb.png", "bubbles_db_profile.png", "bubbles_phases.png", "bubbles_rise.png"):
    p = os.path.join(out, name)
    check(os.path.exists(p) and os.path.getsize(p) > 5000 and open(p, "rb").read(4) == b"\x89PNG", "%s written" % name)
r = fc.load(case, out)
pr = r["profiles"]
check(np.all(np.isfinite(pr["d_b_HorioNonaka"])) and np.all(np.isfinite(pr["d_b_Darton"])),
      "correlations evaluated (U_mf from Wen-Yu: %s)" % r["profiles"].get("U_mf", "attr"))
check(np.all(np.diff(pr["d_b_Darton"]) > 0), "Darton d_b grows with height")
# the script also runs on its own
import subprocess  # noqa: E402
rr = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), "..", "scripts", "plot_bubbles.py"),
                     os.path.join(out, "bubbles.h5"), os.path.join(case, "plots2")], capture_output=True, text=True)
check(rr.returncode == 0 and os.path.exists(os.path.join(case, "plots2", "bubbles_db_profile.png")), "plot script runs standalone")
check.done()
