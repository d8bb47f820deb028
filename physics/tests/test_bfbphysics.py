#!/usr/bin/python3
"""Unit test of the ctypes binding physics/python/bfbphysics.py against the library it
loads, and of tutorials/bfbCaseSettings.py, which takes t_col and the DEM step from it."""
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, os.path.join(ROOT, "tests", "python"))
import bfbphysics  # noqa: E402
from bfbtest import check, finish  # noqa: E402


def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b))


def main():
    # the paper's particle (Table 2): d = 0.125 mm, rho = 1680 kg/m3, k_n = 1000 N/m
    m = bfbphysics.sphere_mass(0.0625e-3, 1680.0)
    check(close(m, 4.0 / 3.0 * math.pi * 0.0625e-3**3 * 1680.0, 1e-15), "sphere mass %.6e kg" % m)
    m_eff = bfbphysics.lsd_effective_mass(m, m)
    check(close(m_eff, 0.5 * m, 1e-15) and bfbphysics.lsd_effective_mass(m, math.inf) == m,
          "effective mass of a pair and of a wall")
    t_col = bfbphysics.lsd_collision_time(1000.0, m_eff, 0.9)
    check(2.8e-6 < t_col < 3.0e-6, "t_col of the paper's pair %.6e s (2.8 .. 3.0 us)" % t_col)
    # the consistent damped oscillator: t_col = pi sqrt(m/k) sqrt(1 + ln^2 e/pi^2)
    ln_e = math.log(0.9)
    check(close(t_col, math.pi * math.sqrt(m_eff / 1000.0) * math.sqrt(1 + ln_e**2 / math.pi**2), 1e-14),
          "t_col is the damped half period")
    check(close(bfbphysics.lsd_collision_time(1000.0, m_eff, 1.0), math.pi * math.sqrt(m_eff / 1000.0), 1e-15),
          "t_col without damping is pi sqrt(m/k)")
    try:
        bfbphysics.lsd_damping(1000.0, m_eff, 0.0)
        check(False, "e = 0 is refused")
    except ValueError as e:
        check("restitution" in str(e), "e = 0 is refused: %s" % e)
    limit = bfbphysics.lsd_step_limit(t_col, 50)
    n = bfbphysics.lsd_substeps(2e-5, t_col, 50)
    check(limit == t_col / 50 and n == math.ceil(2e-5 / limit) and 2e-5 / n <= limit < 2e-5 / (n - 1),
          "DEM step: %d sub-steps of a 2e-5 s CFD step at t_col/50" % n)
    check(bfbphysics.lsd_substeps(1.0, 12.5, 50) == 4, "a whole number of limits is that many sub-steps")

    check(close(bfbphysics.particle_reynolds(0.9, 1.2, 5e-4, 0.5, 1.8e-5), 15.0, 1e-14), "Re_p")
    check(math.isnan(bfbphysics.particle_reynolds(0.9, 1.2, 5e-4, 0.5, 0.0)), "Re_p NaN for mu = 0")
    check(close(bfbphysics.umf_wenyu(5e-4, 1.2, 2500.0, 1.8e-5, 9.81), 0.1885190186070415, 1e-12),
          "Wen-Yu U_mf of 0.5 mm sand in air")
    check(math.isnan(bfbphysics.umf_wenyu(5e-4, 2500.0, 1.2, 1.8e-5, 9.81)), "U_mf NaN for rho_p < rho_g")

    # the tutorials' case settings carry the library's t_col and DEM step
    script = os.path.join(ROOT, "tutorials", "bfbCaseSettings.py")
    for full in ([], ["--full"]):
        out = subprocess.run([sys.executable, script, "--T0", "673", "--Ug", "0.165", "--dp", "1.25e-4"] + full,
                             capture_output=True, text=True, check=True).stdout
        v = dict(re.findall(r"(?m)^(\w+)\s+([^;]+);", out))
        kn, radius = float(v["kn"]), float(v["radius"])
        mi = bfbphysics.sphere_mass(radius, 1680.0)
        t = bfbphysics.lsd_collision_time(kn, bfbphysics.lsd_effective_mass(mi, mi), 0.9)
        sub = bfbphysics.lsd_substeps(float(v["dtCfd"]), t, 50)
        check(float(v["collisionTime"]) == float("%.10g" % t)
              and float(v["dtDem"]) == float("%.10g" % (float(v["dtCfd"]) / sub)),
              "bfbCaseSettings.py %s: collisionTime %s s, dtDem %s s (%d sub-steps) from libbfbphysics"
              % (full[0] if full else "quick", v["collisionTime"], v["dtDem"], sub))
    finish()


if __name__ == "__main__":
    main()
