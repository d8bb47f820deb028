#!/usr/bin/python3
"""Verification case 3: the fluidization curve.

Runs tutorials/verification/fluidizationCurve (the LIGGGHTS-settled bed of packedBed,
periodic sideways, fluidized by a slow ramp of the superficial velocity U to about
2 U_mf) and checks:
  - above U_mf the bed pressure drop equals the bed weight per area (less buoyancy)
    within 3%, or within the 95% interval of its mean where that is wider;
  - the measured U_mf (the fixed-bed line, through the origin, meets the plateau) is
    within 15% of Ergun's prediction at the simulated eps_mf (the bed's gas fraction
    just below U_mf); the Wen-Yu correlation is printed beside it.
  - at every CFD step the inlet mass flow is rho_b U A (the bed rests on the inlet face,
    as in the tutorials; the feed enters with gas fraction 1).
usage: fluidizationCurve.py [--case DIR]  (DIR: an already run case, to re-check)

Measured (2026-12-24, the DEM restarts written in place): plateau +1.78 +- 8.08% (95%
CI) of the bed weight with hooke/stiffness, -0.65 +- 5.79% with gran/lsd; U_mf -7.8% and
+2.8% against Ergun at eps_mf = 0.408.  (An earlier gran/lsd run gave -3.29%: inside the
interval.)  Measured (2026-12-22, the bed on the inlet face, the feed's own viscosity 3.15e-5 Pa s):
plateau +1.5% of the bed weight, U_mf -7.8% against Ergun at eps_mf = 0.408 (earlier,
the bed on a floor 1 mm above the inlet and mu 2.70e-5: +0.7%, +7.7%).  The bed is 6
cells high, so its edge cells decide: with a linear face mean of eps rho/A the faces
where the bed meets particle-free gas carried the flux at almost no pressure difference
(plateau -8%, U_mf +23%); with its harmonic mean the gas felt more drag across such a
face than the particles received, ~4% of the weight in this slugging column (plateau
+5.0%, U_mf +15%).  The solver now interpolates eps rho and A separately (pEqn.H), which
makes the faces' drag sum to the cells', rebuilds the cell velocity from the face
velocities, and the coupling hands the solids' pressure force of particle-free cells to
their neighbours with particles (bfb_solids_force_to_particle_cells)."""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from scipy.optimize import brentq

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "physics", "python"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials"))
import bfbphysics  # noqa: E402
from bfbTimeAverage import time_average  # noqa: E402
from bfbtest import CATALYST, FEED_GAS, check, check_feed, ergun_gradient, finish, read_scalar_field  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "fluidizationCurve")
MU, D, RHO_P, G = FEED_GAS.mu, CATALYST.d, CATALYST.rho, 9.81
RHO_G = FEED_GAS.rho
AREA = 1e-6                     # m2, 1 x 1 mm
Y_PROBES = (0.0, 0.00775)       # m: the inlet face, the probe above the bed
U_MAX, T_RAMP = 0.0125, 0.1     # 0/U: U = U_MAX t/T_RAMP
NX, NY, NZ = 2, 16, 2
def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default=None)
    a = ap.parse_args()
    work = None
    case = a.case
    if case is None:
        work = tempfile.mkdtemp(prefix="bfb_fluidization_")
        case = os.path.join(work, "fluidizationCurve")
        # the case alone, outside the tree, as a user copies it (its Allrun finds the
        # packedBed settling it shares through BFB_PROJECT_DIR)
        subprocess.run(["cp", "-r", CASE, case], check=True)
        subprocess.run(["./Allclean"], cwd=case, check=True)
        if subprocess.run(["./Allrun"], cwd=case).returncode != 0:
            raise SystemExit("FAIL: the case did not run")
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    n_particles = int(re.search(r"LIGGGHTS with (\d+) particles", log).group(1))
    weight = n_particles * RHO_P * math.pi / 6 * D**3 * G * (1 - RHO_G / RHO_P) / AREA  # Pa

    probes = np.loadtxt(os.path.join(case, "postProcessing", "probes", "0", "p"))
    inlet = np.loadtxt(os.path.join(case, "postProcessing", "inletPressure", "0",
                                    "surfaceFieldValue.dat"), comments="#")
    n = min(len(probes), len(inlet))
    t = probes[:n, 0]
    dp = inlet[:n, 1] - probes[:n, 1] - RHO_G * G * (Y_PROBES[1] - Y_PROBES[0])
    U = U_MAX * np.minimum(t, T_RAMP) / T_RAMP

    # The feed of every step: U_g of the ramp at the step's end time
    dt = float(re.search(r"^deltaT\s+([^;]+);", open(os.path.join(case, "system", "controlDict")).read(),
                         re.M).group(1))
    check_feed(log, "fluidized, serial", lambda i: U_MAX * min((i + 1) * dt, T_RAMP) / T_RAMP, AREA,
               FEED_GAS.M)

    # eps_mf: the bed's gas fraction at the last write below U_mf (rows inside the bed)
    u_wy = bfbphysics.umf_wenyu(D, RHO_G, RHO_P, MU, G)
    times = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and d != "0"), key=float)
    below = [d for d in times if U_MAX * float(d) / T_RAMP < 0.8 * u_wy]
    eps = read_scalar_field(os.path.join(case, below[-1], "voidfraction")).reshape(NZ, NY, NX).mean(axis=(0, 2))
    eps_mf = eps[1:4].mean()    # rows 0.5 .. 2 mm: inside the bed (0 .. ~3.2 mm)

    # Fixed-bed line through the origin, from U < 0.5 U_mf(Wen-Yu), and the plateau
    fixed = (U > 0.05 * u_wy) & (U < 0.5 * u_wy)
    slope = np.sum(dp[fixed] * U[fixed]) / np.sum(U[fixed] ** 2)
    plateau = U > 1.5 * u_wy
    dp_plateau = np.mean(dp[plateau])
    # the plateau's own spread: the mean's 95% interval from the signal's autocorrelation
    ci = time_average(dp[plateau]) if plateau.sum() > 10 else dict(half_width_95=float("nan"), n_eff=0.0)
    # The pressure drop jitters from step to step by about half the weight, so that the
    # plateau's mean is known to about +-6-8% only (95%): within 3%, or within the run's
    # own interval where that is wider (a difference inside it is not one at all).
    tolerance = max(0.03, ci["half_width_95"] / weight)
    check(plateau.sum() > 10 and abs(dp_plateau / weight - 1) < tolerance,
          "plateau: dP = %.3f +- %.3f Pa (95%% CI, %.0f effective samples) vs bed weight per area %.3f Pa "
          "(%d particles), error %.2f%% (< %.1f%%: 3%% or the interval)"
          % (dp_plateau, ci["half_width_95"], ci["n_eff"], weight, n_particles, 100 * (dp_plateau / weight - 1),
             100 * tolerance))
    u_mf = weight / slope
    # Ergun at eps_mf: the bed's own dP/L, (1 - eps)(rho_p - rho_g) g, at U_mf
    u_ergun = brentq(lambda u: ergun_gradient(u, eps_mf) - (1 - eps_mf) * (RHO_P - RHO_G) * G, 1e-8, 1.0)
    check(abs(u_mf / u_ergun - 1) < 0.15,
          "U_mf = %.3e m/s measured vs %.3e m/s from Ergun at eps_mf = %.3f, error %.1f%% (< 15%%); "
          "Wen-Yu: %.3e m/s" % (u_mf, u_ergun, eps_mf, 100 * (u_mf / u_ergun - 1), u_wy))
    if work:
        shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
