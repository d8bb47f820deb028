#!/usr/bin/python3
"""catalyticMethanation in Debian's reactingFoam: a closed box (walls all round, 2x2x2
cells) of the paper's feed CO:H2:Ar = 0.2:0.6:0.2 at 673 K and 1 atm over a catalyst
of rho_p = 1680 kg/m3 at a uniform gas fraction 0.4 (0/voidfraction, read by the
option since no solver registers it).  Combustion model none: only the option reacts.

The option starts after the first step (cellSetOption's timeStart): reactingFoam's first
step does not conserve mass when psi changes in it (psi's old-time field is stored only
when first asked for, after the energy equation has changed psi; measured: the density
falls by 0.77% in a reacting first step), which would blur the balances below.

Run A (heatRelease gas, rosenbrock, temperature adiabatic):
  - the elements C, H, O, Ar are conserved (target 1e-10 relative);
  - the total enthalpy sum V rho (h + sum_i Y_i Hc_i) is conserved (dpdt off);
  - Y in [0, 1], summing to 1; no NaN; R1 > 0;
  - R1 of the first step = rho_p (1 - eps) r_METH(feed) within a few %, with r_METH from
    'bfbChem rates' (0.66788 mol/(s kg_cat) at 673 K).
Run B (heatRelease none, cvode, temperature frozen): T stays at 673 K.
Run C: an unknown 'backend' is a FatalIOError naming the keyword and allowed values;
a gas without CO2 is a FatalIOError naming CO2; the default 'temperature coupled' without
the coupling's particle fields (reactingFoam) is a FatalIOError naming them and the
alternatives; a cell at 50 Pa (below libbfbchem's
pressure range) is a FatalError naming the cell, its state and libbfbchem's message.
usage: closedBox.py [--keep DIR]"""
import argparse
import json
import os
import shutil
import subprocess
import tempfile

import numpy as np

from methanationCase import (R_UNIVERSAL, SPECIES, common_constant, element_moles, feed_Y, fv_options, ha, hc,
                             header, read_fields, read_thermo, scalar_field, sh, time_dirs, write)
from bfbtest import check, finish  # noqa: E402 (path set by methanationCase)

N_CELLS = 8
DT = 5e-6         # s
N_STEPS = 200
T0, P0, EPS, RHO_P = 673.0, 101325.0, 0.4, 1680.0


def make_case(case, options, P0=P0, chem_inp=None):
    constant = os.path.join(case, "constant")
    common_constant(constant, chem_inp)
    # from the second step on (see the notes above)
    write(os.path.join(constant, "fvOptions"),
          fv_options("    timeStart %.10g;\n    duration 1;\n%s" % (1.5 * DT, options)))
    write(os.path.join(case, "system", "blockMeshDict"), header("dictionary", "blockMeshDict") + """
scale 0.01;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (2 2 2) simpleGrading (1 1 1));
boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
""")
    write(os.path.join(case, "system", "controlDict"), header("dictionary", "controlDict") + """
application     reactingFoam;
libs            ("libbfbCatalyticMethanation.so");
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %.10g;
deltaT          %.10g;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
timePrecision   10;
runTimeModifiable false;
functions
{
    writeRhoH { type writeObjects; libs ("libutilityFunctionObjects.so"); objects (rho h); writeControl writeTime; }
}
""" % (N_STEPS * DT, DT))
    write(os.path.join(case, "system", "fvSchemes"), header("dictionary", "fvSchemes") + """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) Gauss upwind;
    div(phi,Yi_h) Gauss upwind;
    div(phi,K) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    # Tight tolerances: the checks are at round-off level
    write(os.path.join(case, "system", "fvSolution"), header("dictionary", "fvSolution") + """
solvers
{
    "rho.*" { solver diagonal; }
    "p.*" { solver PCG; preconditioner DIC; tolerance 1e-30; relTol 0; maxIter 50; }
    "(U|h|Yi).*" { solver smoothSolver; smoother GaussSeidel; tolerance 1e-30; relTol 0; maxIter 20; }
}
PIMPLE { momentumPredictor no; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; }
""")
    thermo = read_thermo(constant)
    Y0 = feed_Y(thermo)
    zg = "    walls { type zeroGradient; }"
    for s in (x for x in SPECIES if x in thermo):
        write(os.path.join(case, "0", s), scalar_field(s, Y0[s], zg))
    write(os.path.join(case, "0", "Ydefault"), scalar_field("Ydefault", 0.0, zg))
    write(os.path.join(case, "0", "T"), scalar_field("T", T0, zg, "[0 0 0 1 0 0 0]"))
    write(os.path.join(case, "0", "p"), scalar_field("p", P0, zg, "[1 -1 -2 0 0 0 0]"))
    write(os.path.join(case, "0", "voidfraction"), scalar_field("voidfraction", EPS, zg))
    write(os.path.join(case, "0", "U"), header("volVectorField", "U")
          + "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            "boundaryField { walls { type noSlip; } }\n")
    sh(["blockMesh"], case)
    return thermo, Y0


def run_case(case, options):
    thermo, Y0 = make_case(case, options)
    _, out = sh(["reactingFoam"], case)
    times = [t for t in time_dirs(case) if float(t) > 1.5 * DT]  # reacting steps
    fields = {t: read_fields(case, t, N_CELLS, SPECIES + ["T", "p", "R1", "R2", "rho", "h"]) for t in times}
    return thermo, Y0, times, fields, out


def start_density(thermo, Y0):
    """The perfect gas of 0/ (T0, P0, feed) with OpenFOAM's constants, kg/m3."""
    return P0 / (R_UNIVERSAL * T0 * sum(Y0[s] / thermo[s][0] for s in SPECIES))


def rate_at_feed():
    p = subprocess.run(["bfbChem", "rates", "-T", str(T0), "-p", str(P0), "-X", "CO=0.2,H2=0.6,Ar=0.2",
                        "--json"], stdout=subprocess.PIPE, universal_newlines=True, check=True)
    return json.loads(p.stdout)["r_METH"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_methanationBox_")

    # ---- A: heat release into the gas -------------------------------------------------
    case = os.path.join(work, "boxGas")
    thermo, Y0, times, F, out = run_case(case, "    temperature adiabatic;")
    check("catalyticMethanation catalyst: 8 cells integrated" in out,
          "reactingFoam loaded libbfbCatalyticMethanation.so; log line per step")
    check("voidfraction' (read)" in out, "gas fraction read from 0/voidfraction")
    last = F[times[-1]]
    finite = all(np.all(np.isfinite(F[t][n])) for t in times for n in F[t])
    check(finite and len(times) == N_STEPS - 1, "%d reacting steps, no NaN" % len(times))
    ymin = min(F[t][s].min() for t in times for s in SPECIES)
    ymax = max(F[t][s].max() for t in times for s in SPECIES)
    ysum = max(np.abs(sum(F[t][s] for s in SPECIES) - 1).max() for t in times)
    check(ymin >= 0 and ymax <= 1 and ysum < 1e-12,
          "Y bounded: min %.3g, max %.3g, |sum - 1| <= %.1e" % (ymin, ymax, ysum))

    # Elements: per kg gas from 0/ and the end, times the density (closed box: constant,
    # and the step before the first reacting one changes nothing)
    E0 = element_moles(thermo, {s: np.full(N_CELLS, Y0[s]) for s in SPECIES})
    rho1 = np.full(N_CELLS, start_density(thermo, Y0))
    rhoN = last["rho"]
    drho = np.abs(rhoN / rho1 - 1).max()
    E_start = (E0 * rho1).sum(axis=1)
    E_end = (element_moles(thermo, last) * rhoN).sum(axis=1)
    err = np.abs(E_end / E_start - 1)
    conv = 1 - last["CO"].mean() / Y0["CO"]
    check(err.max() < 1e-10,
          "elements conserved over %d reacting steps (CO conversion %.1f%%): relative error C %.1e, H %.1e, O %.1e, Ar %.1e"
          " (target 1e-10); gas mass drift %.1e" % (len(times), 100 * conv, *err, drho))

    # Total enthalpy h + sum_i Y_i Hc_i (dpdt off: no compression work), from the feed
    # at 673 K (its absolute enthalpy from the same NASA polynomials) to the end
    Hc = {s: hc(thermo, s) for s in SPECIES}
    H0 = (rho1 * sum(Y0[s] * ha(thermo, s, T0) for s in SPECIES)).sum()
    HN = (rhoN * (last["h"] + sum(last[s] * Hc[s] for s in SPECIES))).sum()
    released = abs((rhoN * sum((last[s] - Y0[s]) * Hc[s] for s in SPECIES)).sum())
    check(abs(HN - H0) < 1e-9 * released,
          "total enthalpy conserved: |dH| / heat released = %.1e (T 673 -> %.2f K)"
          % (abs(HN - H0) / released, last["T"].mean()))

    # First-step rate
    r_feed = rate_at_feed()
    R1_first = F[times[0]]["R1"].mean()
    R1_inst = RHO_P * (1 - EPS) * r_feed * 1e-3
    check(abs(R1_first / R1_inst - 1) < 0.03,
          "R1 over the first step (%g s) = %.5f kmol/(m3 s) vs rho_p (1-eps) r_METH = %.5f (r_METH %.5f mol/(s kg_cat)):"
          " %+.2f%% (within 3%%)" % (DT, R1_first, R1_inst, r_feed, 100 * (R1_first / R1_inst - 1)))
    check(min(F[t]["R1"].min() for t in times) > 0, "R1 > 0 throughout")
    # R1 is the CH4 production: the CH4 in the box is the time integral of R1
    ch4_kmol = (last["rho"] * last["CH4"]).mean() / thermo["CH4"][0]
    R1_int = sum(F[t]["R1"].mean() for t in times) * DT
    check(abs(R1_int / ch4_kmol - 1) < 1e-9, "sum R1 dt = CH4 formed (%.3e kmol/m3): %.1e relative"
          % (ch4_kmol, abs(R1_int / ch4_kmol - 1)))

    # ---- B: thermostat ----------------------------------------------------------------
    case = os.path.join(work, "boxNone")
    thermo, Y0, times, F, out = run_case(case, "    heatRelease none;\n    backend cvode;\n    temperature frozen;")
    dT = max(np.abs(F[t]["T"] - T0).max() for t in times)
    last = F[times[-1]]
    rho1 = np.full(N_CELLS, start_density(thermo, Y0))
    E_start = (element_moles(thermo, {s: np.full(N_CELLS, Y0[s]) for s in SPECIES}) * rho1).sum(axis=1)
    err = np.abs((element_moles(thermo, last) * last["rho"]).sum(axis=1) / E_start - 1)
    conv = 1 - last["CO"].mean() / Y0["CO"]
    check(dT < 1e-6, "heatRelease none (cvode, frozen): T stays at 673 K: max |T - 673| = %.1e K"
          " at CO conversion %.1f%%" % (dT, 100 * conv))
    check(err.max() < 1e-10, "heatRelease none: elements to %.1e" % err.max())
    R1_first_B = F[times[0]]["R1"].mean()
    check(abs(R1_first_B / R1_inst - 1) < 0.03, "cvode/frozen first-step R1 %.5f vs %.5f (%+.2f%%)"
          % (R1_first_B, R1_inst, 100 * (R1_first_B / R1_inst - 1)))

    # ---- C: a wrong keyword value ------------------------------------------------------
    case = os.path.join(work, "boxBad")
    make_case(case, "    backend rk45;")
    rc, out = sh(["reactingFoam"], case, expect_ok=False)
    check(rc != 0 and "keyword 'backend'" in out and "rk45" in out and "rosenbrock" in out,
          "backend rk45: FatalIOError naming the keyword and the allowed values")
    case = os.path.join(work, "boxNoCO2")
    os.makedirs(case)
    inp = os.path.join(case, "chem.inp")
    write(inp, "ELEMENTS\nC H O AR\nEND\nSPECIES\nCO H2 CH4 H2O AR\nEND\n")
    make_case(case, "", chem_inp=inp)
    rc, out = sh(["reactingFoam"], case, expect_ok=False)
    check(rc != 0 and "gas species CO2 is missing" in out, "a gas without CO2: FatalIOError naming CO2")
    case = os.path.join(work, "boxNoParticles")
    make_case(case, "")
    rc, out = sh(["reactingFoam"], case, expect_ok=False)
    check(rc != 0 and "temperature coupled" in out and "particleTemperature" in out and "adiabatic" in out,
          "the default 'temperature coupled' without the CFD-DEM coupling's particle fields: FatalIOError "
          "naming the field and the alternatives")
    case = os.path.join(work, "boxVacuum")
    make_case(case, "    temperature adiabatic;", P0=50.0)
    rc, out = sh(["reactingFoam"], case, expect_ok=False)
    m = [l for l in out.splitlines() if "the chemistry failed in cell" in l]
    check(rc != 0 and len(m) == 1 and "T = 673 K, p = 50 Pa" in m[0] and "Y (CO H2 CH4 H2O CO2 Ar)" in m[0]
          and "pressure" in m[0],
          "a cell at 50 Pa (outside libbfbchem's range): FatalError with the cell and its state:\n     %s"
          % (m[0] if m else out[-300:]))
    if not a.keep:
        shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
