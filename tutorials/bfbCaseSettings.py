#!/usr/bin/python3
"""Writes the system/caseSettings of the bubbling-bed tutorials (methanationBFB, coldBFB)
to stdout: every number of a case, read by its dictionaries (#include) and, through
couplingProperties' demVariables, by its DEM scripts.

usage: bfbCaseSettings.py --T0 K --Ug m/s --dp m [--full | --narrow] [--endTime s]
  quick (default): 5 x 30 x 0.5 mm, 3 mm bed, k_n = 10 N/m, CFD step 2e-5 s, 0.4 s
  --narrow: the paper's heights at the quick width: 5 x 90 x 0.5 mm, 12 mm bed (so that
            the catalyst per feed W/F, the bed's aspect for the bubbles and the gas
            residence time are the paper's), the quick variant's k_n and steps, 1 s
  --full: the paper's Table 2: 15 x 90 x 0.5 mm, 12 mm bed, k_n = 1000 N/m, 1e-5 s, 15 s
The DEM step is the largest whole fraction of the CFD step at or below t_col/50 (fix
contact/lsd's default check, dt_fraction 50), t_col of the LSD contact with e = 0.9: both
from libbfbphysics (physics/python/bfbphysics.py), the code fix contact/lsd runs."""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "physics", "python"))
import bfbphysics  # noqa: E402

RHO_P = 1680.0          # kg/m3, Table 2
RESTITUTION = 0.9       # Table 2
CELL = 0.0005           # m, Table 2
DEPTH = 0.0005          # m, the quasi-3D reactor's depth
PACKING = 0.6           # solid fraction of the settled bed, for the particle count
DT_FRACTION = 50        # fix contact/lsd's default: DEM step <= t_col/50


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--T0", type=float, required=True)
    ap.add_argument("--Ug", type=float, required=True)
    ap.add_argument("--dp", type=float, required=True)
    variant = ap.add_mutually_exclusive_group()
    variant.add_argument("--full", action="store_true")
    variant.add_argument("--narrow", action="store_true")
    ap.add_argument("--endTime", type=float, default=None)
    ap.add_argument("--writeInterval", type=float, default=None)
    a = ap.parse_args()
    if a.writeInterval is not None and not a.writeInterval > 0:
        ap.error("--writeInterval must be > 0 s (got %g)" % a.writeInterval)
    if a.full:
        width, height, bed, kn, dt_cfd, t_end, dt_write, every = 0.015, 0.090, 0.012, 1000.0, 1e-5, 15.0, 0.1, 10
    elif a.narrow:
        width, height, bed, kn, dt_cfd, t_end, dt_write, every = 0.005, 0.090, 0.012, 10.0, 2e-5, 1.0, 0.02, 5
    else:
        width, height, bed, kn, dt_cfd, t_end, dt_write, every = 0.005, 0.030, 0.003, 10.0, 2e-5, 0.4, 0.02, 5
    t_end = a.endTime if a.endTime else t_end
    dt_write = a.writeInterval if a.writeInterval else dt_write
    # a run shorter than one write interval still writes its end
    dt_write = min(dt_write, t_end)
    vp = math.pi / 6 * a.dp**3
    n = int(round(bed * width * DEPTH * PACKING / vp))
    mass = bfbphysics.sphere_mass(a.dp / 2, RHO_P)
    t_col = bfbphysics.lsd_collision_time(kn, bfbphysics.lsd_effective_mass(mass, mass), RESTITUTION)
    sub = bfbphysics.lsd_substeps(dt_cfd, t_col, DT_FRACTION)
    print("// written by bfbCaseSettings.py: %s variant" % ("full" if a.full else "narrow" if a.narrow else "quick"))
    for k, v in [("width", width), ("height", height), ("depth", DEPTH),
                 ("cellsX", int(round(width / CELL))), ("cellsY", int(round(height / CELL))),
                 ("radius", a.dp / 2), ("nParticles", n), ("bedHeight", bed), ("kn", kn),
                 ("dtCfd", dt_cfd), ("dtDem", dt_cfd / sub),
                 ("endTime", t_end),
                 ("writeInterval", dt_write), ("sampleEvery", 5), ("heatEvery", every),
                 ("T0", a.T0), ("Ug", a.Ug), ("collisionTime", t_col), ("dtFraction", DT_FRACTION)]:
        print("%-14s %.10g;" % (k, v))


if __name__ == "__main__":
    main()
