#!/usr/bin/python3
"""Verification of catalyticMethanation: an isothermal fixed catalyst bed with plug-like
flow, against libbfbchem's plug-flow reactor ('bfbChem pfr').

A 1-D channel (NX x 1 x 1 cells, empty sides) in Debian's reactingFoam: fixed inlet
velocity of the paper's feed CO:H2:Ar = 0.2:0.6:0.2 at 673 K, fixed outlet pressure
1 atm; a bed section of gas fraction 0.4 (rho_p = 1680 kg/m3) between gas-only
sections; heatRelease none (the gas is held at its temperature), temperature frozen.
Run to steady state; the outlet mole fractions of CH4 and CO are compared with
'bfbChem pfr' at the same W/F = catalyst mass / molar feed flow (kg_cat s/mol), the
feed flow taken from the inlet face mass flux.

reactingFoam's gas equations have no eps_g (it only sets the catalyst amount here), so
the gas moves at the superficial velocity through the bed, and W/F is what the two
reactors share.  The laminar gas diffuses axially (D = mu/rho ~ 1e-4 m2/s); the bed
Peclet number U L/D is ~7e3.  The species are convected upwind: a TVD limiter
(limitedLinear) never settles here (its switching at the bed entry keeps the outlet
moving by ~0.4%), while upwind reaches a steady state to all digits; its numerical
diffusion, U dx/2, makes the grid Peclet number of the bed 2 L/dx = 160 (the error it
causes is measured by halving dx: --dx).
Target: 2% relative.  The same case on 2 ranks (decomposed along the channel, the bed
split between them) gives the serial outlet.
usage: fixedBedPfr.py [--keep DIR] [--dx M] [--dt S] [--serial]"""
import argparse
import json
import os
import re
import shutil
import subprocess
import tempfile

import numpy as np

from methanationCase import (SPECIES, common_constant, element_moles, feed_Y, fv_options,
                             header, read_fields, read_thermo, scalar_field, sh, time_dirs, write)
from bfbtest import check, finish  # noqa: E402 (path set by methanationCase)

L_IN, L_BED, L_OUT = 0.01, 0.04, 0.01   # m: gas, bed, gas sections
DX = 0.5e-3                             # m
NX = int(round((L_IN + L_BED + L_OUT) / DX))
AREA = DX * DX                          # m2, the cell cross-section
U_IN = 20.0                             # m/s
DT = 1e-5                               # s: Courant 0.4, 0.5% of the bed residence time
END = 10e-3                             # s: 3.3 flow-through times of the channel
T0, P0, EPS, RHO_P = 673.0, 101325.0, 0.4, 1680.0


def cell_centres():
    return (np.arange(NX) + 0.5) * DX


def make_case(case):
    constant = os.path.join(case, "constant")
    common_constant(constant)
    write(os.path.join(constant, "fvOptions"),
          fv_options("    heatRelease none;\n    temperature frozen;"))
    write(os.path.join(case, "system", "blockMeshDict"), header("dictionary", "blockMeshDict") + """
vertices ((0 0 0) (%(L)g 0 0) (%(L)g %(d)g 0) (0 %(d)g 0) (0 0 %(d)g) (%(L)g 0 %(d)g) (%(L)g %(d)g %(d)g) (0 %(d)g %(d)g));
blocks (hex (0 1 2 3 4 5 6 7) (%(n)d 1 1) simpleGrading (1 1 1));
boundary
(
    inlet { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    sides { type empty; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
""" % {"L": NX * DX, "d": DX, "n": NX})
    write(os.path.join(case, "system", "controlDict"), header("dictionary", "controlDict") + """
application     reactingFoam;
libs            ("libbfbCatalyticMethanation.so");
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %.10g;
deltaT          %.10g;
writeControl    timeStep;
writeInterval   %d;
writeFormat     ascii;
writePrecision  12;
timePrecision   8;
runTimeModifiable false;
""" % (END, DT, int(round(2e-3 / DT))))
    write(os.path.join(case, "system", "fvSchemes"), header("dictionary", "fvSchemes") + """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) Gauss linearUpwind grad(U);
    div(phi,Yi_h) Gauss upwind;
    div(phi,K) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(os.path.join(case, "system", "fvSolution"), header("dictionary", "fvSolution") + """
solvers
{
    "rho.*" { solver diagonal; }
    "p.*" { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    "(U|h|Yi).*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-14; relTol 0; }
}
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; }
""")
    thermo = read_thermo(constant)
    Y0 = feed_Y(thermo)
    x = cell_centres()
    eps = np.where((x > L_IN) & (x < L_IN + L_BED), EPS, 1.0)

    def bc(inlet, outlet):
        return ("    inlet { %s }\n    outlet { %s }\n    sides { type empty; }" % (inlet, outlet))
    for s in SPECIES:
        write(os.path.join(case, "0", s), scalar_field(
            s, Y0[s], bc("type fixedValue; value uniform %.17g;" % Y0[s], "type zeroGradient;")))
    write(os.path.join(case, "0", "Ydefault"), scalar_field(
        "Ydefault", 0.0, bc("type fixedValue; value uniform 0;", "type zeroGradient;")))
    write(os.path.join(case, "0", "T"), scalar_field(
        "T", T0, bc("type fixedValue; value uniform %g;" % T0, "type zeroGradient;"), "[0 0 0 1 0 0 0]"))
    write(os.path.join(case, "0", "p"), scalar_field(
        "p", P0, bc("type zeroGradient;", "type fixedValue; value uniform %g;" % P0), "[1 -1 -2 0 0 0 0]"))
    write(os.path.join(case, "0", "voidfraction"), scalar_field(
        "voidfraction", list(eps), bc("type zeroGradient;", "type zeroGradient;")))
    write(os.path.join(case, "0", "U"), header("volVectorField", "U")
          + "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (%g 0 0);\nboundaryField\n{\n%s\n}\n"
          % (U_IN, bc("type fixedValue; value uniform (%g 0 0);" % U_IN, "type zeroGradient;")))
    sh(["blockMesh"], case)
    return thermo, Y0, eps


def inlet_mass_flow(case, time):
    """Mass flow through the inlet face, kg/s (phi is negative into the domain)."""
    text = open(os.path.join(case, time, "phi")).read()
    block = re.search(r"inlet\s*\{(.*?)\}", text.split("boundaryField", 1)[1], re.S).group(1)
    m = re.search(r"value\s+(?:uniform\s+([-+.eE0-9]+)|nonuniform\s+List<scalar>\s*1\s*\(\s*([-+.eE0-9]+))", block)
    return -float(m.group(1) or m.group(2))


def mole_fractions(thermo, Y):
    n = {s: Y[s] / thermo[s][0] for s in SPECIES}
    N = sum(n.values())
    return {s: n[s] / N for s in SPECIES}


def main():
    global DX, DT, NX, AREA
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--dx", type=float, default=0.5e-3, help="cell size, m (default %(default)g)")
    ap.add_argument("--dt", type=float, default=1e-5, help="time step, s (default %(default)g)")
    ap.add_argument("--serial", action="store_true", help="leave out the 2-rank run")
    a = ap.parse_args()
    DX, DT = a.dx, a.dt
    NX = int(round((L_IN + L_BED + L_OUT) / DX))
    AREA = DX * DX
    work = a.keep or tempfile.mkdtemp(prefix="bfb_methanationPfr_")
    case = os.path.join(work, "fixedBed")
    thermo, Y0, eps = make_case(case)
    par = os.path.join(work, "fixedBedParallel")
    shutil.copytree(case, par)
    _, out = sh(["reactingFoam"], case)
    times = [t for t in time_dirs(case) if float(t) > 0]
    names = SPECIES + ["T", "R1", "R2"]
    last, before = (read_fields(case, t, NX, names) for t in (times[-1], times[-2]))

    X_out = mole_fractions(thermo, {s: np.array([last[s][-1]]) for s in SPECIES})
    X_before = mole_fractions(thermo, {s: np.array([before[s][-1]]) for s in SPECIES})
    change = max(abs(X_out[s][0] - X_before[s][0]) for s in ("CH4", "CO"))
    check(change < 1e-6, "steady state: outlet X_CH4, X_CO changed by %.1e between t = %s and %s s"
          % (change, times[-2], times[-1]))

    mdot = inlet_mass_flow(case, times[-1])
    M_feed = 1.0 / sum(Y0[s] / thermo[s][0] for s in SPECIES) * 1e-3     # kg/mol
    F = mdot / M_feed                                                     # mol/s
    W = RHO_P * ((1 - eps) * AREA * DX).sum()                             # kg_cat
    WF = W / F
    p = subprocess.run(["bfbChem", "pfr", "-T", str(T0), "-p", str(P0), "-X", "CO=0.2,H2=0.6,Ar=0.2",
                        "--W-over-F", "%.12g" % WF, "--json"], stdout=subprocess.PIPE,
                       universal_newlines=True, check=True)
    ref = json.loads(p.stdout)
    print("W/F = %.6g kg_cat s/mol (W %.4e kg, F %.4e mol/s), %d cells in the bed"
          % (WF, W, F, int((eps < 1).sum())))
    for s, r in (("CH4", "CH4"), ("CO", "CO"), ("H2O", "H2O"), ("CO2", "CO2")):
        print("  outlet X_%-3s reactingFoam %.6f  bfbChem pfr %.6f  (%+.3f%%)"
              % (s, X_out[s][0], ref[r], 100 * (X_out[s][0] / ref[r] - 1)))
    for s in ("CH4", "CO"):
        e = X_out[s][0] / ref[s] - 1
        check(abs(e) < 0.02, "outlet X_%s = %.5f vs plug flow %.5f: %+.2f%% (target 2%%)"
              % (s, X_out[s][0], ref[s], 100 * e))

    # The gas decelerates through the bed (fewer moles, denser): reactingFoam's energy
    # equation turns its kinetic energy, (20^2 - 18^2)/2 ~ 40 J/kg, into ~0.02 K of heat
    dT = np.abs(last["T"] - T0).max()
    check(dT < 0.1, "heatRelease none: isothermal but for the kinetic energy, max |T - 673| = %.1e K" % dT)
    # Elements at steady state: what comes out per kg is what went in
    E_in = element_moles(thermo, {s: np.array([Y0[s]]) for s in SPECIES})[:, 0]
    E_out = element_moles(thermo, {s: np.array([last[s][-1]]) for s in SPECIES})[:, 0]
    err = np.abs(E_out / E_in - 1).max()
    check(err < 1e-6, "element mass fractions outlet vs inlet: %.1e" % err)
    inbed = eps < 1
    check(last["R1"][inbed].min() > 0 and np.all(last["R1"][~inbed] == 0),
          "R1 > 0 in the bed (%.3g .. %.3g kmol/(m3 s)), 0 outside" % (last["R1"][inbed].min(), last["R1"][inbed].max()))
    steps = re.findall(r"catalyticMethanation catalyst: (\d+) cells integrated", out)
    check(len(steps) > 0 and all(int(n) == inbed.sum() for n in steps),
          "only the %d bed cells integrated, every step" % inbed.sum())

    if not a.serial:
        write(os.path.join(par, "system", "decomposeParDict"), header("dictionary", "decomposeParDict")
              + "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
        sh(["decomposePar", "-force"], par)
        _, pout = sh(["mpirun", "--oversubscribe", "-np", "2", "reactingFoam", "-parallel"], par)
        sh(["reconstructPar", "-latestTime"], par)
        plast = read_fields(par, time_dirs(par)[-1], NX, names)
        X_par = mole_fractions(thermo, {s: np.array([plast[s][-1]]) for s in SPECIES})
        d = max(abs(X_par[s][0] / X_out[s][0] - 1) for s in ("CH4", "CO"))
        dR = np.abs(plast["R1"] - last["R1"]).max() / last["R1"].max()
        n_par = re.findall(r"catalyticMethanation catalyst: (\d+) cells integrated", pout)
        check(d < 1e-8 and dR < 1e-8 and n_par and int(n_par[-1]) == inbed.sum(),
              "2 ranks: outlet X_CH4, X_CO as serial to %.1e, R1 to %.1e; %s bed cells summed over ranks"
              % (d, dR, n_par[-1] if n_par else "?"))
    if not a.keep:
        shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
