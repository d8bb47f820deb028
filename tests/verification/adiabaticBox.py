#!/usr/bin/python3
"""Verification case 1 (thermochemistry): an adiabatic closed box with a resting
catalyst bed, no inflow.

tutorials/verification/adiabaticBox: a closed 1 mm box, 2 x 2 x 2 cells, walls all round
(adiabatic: zero-gradient T), no gravity; 512 fixed catalyst particles (0.125 mm,
1680 kg/m3) on a simple-cubic lattice of touching spheres, eps_g = 1 - pi/6; the gas
starts as the paper's feed CO:H2:Ar = 0.2:0.6:0.2 at 673 K and 1 atm and reacts on the
catalyst (fvOption catalyticMethanation, heat into the gas) until it reaches equilibrium.

The energy equation has no pressure work (the paper's Eq. (3)), so the model conserves
the gas's absolute enthalpy (sensible + formation, 'gas H' in the log) plus the
particles' m c T, while the pressure of the closed box follows the gas (it rises from
1 atm: the heating outweighs the mole loss of CO + 3 H2 -> CH4 + H2O).  The end state is
the equilibrium at fixed (h, p_final).

The particles' heat capacity is made negligible (thermalCapacity 1e-3 J/(kg K): the bed
holds 0.3% of the gas's heat capacity) so that the gas is nearly adiabatic on its own;
what the bed takes to follow the gas, C_bed (T_end - T0), is subtracted from the gas's
enthalpy before asking bfbChem for the equilibrium (a start temperature T0' with
h_feed(T0') = h_feed(T0) - C_bed (T_end - T0)/m_gas, about 1 K below T0), so the
comparison is exact for the modelled bed too.  Such a bed has a thermal time constant
m c/(hA) of ~1e-8 s, 1e4 times below the CFD step: fix bfb/exchange integrates it
exactly, and the test also checks that the coupling keeps the bed's temperature
physical (between the gas's initial and final temperature).

Checks, at two CFD steps (1e-4 s and 2e-5 s):
  - total enthalpy (gas H + particles m c T) conserved to 1e-8 relative at every step,
    from the initial state of 0/ (computed independently from constant/thermo);
  - the elements C, H, O, Ar, sum over cells of eps rho Y_k V w_ek / W_k, conserved to
    1e-10 relative (initial from 0/, final from the last time directory);
  - the final mole fractions equal bfbChem's adiabatic (h, p_final) equilibrium within
    1e-3 (and T within 1 K);
  - the mean particle temperature stays within [T0, T_end] (+-1 K);
  - no NaN, the log has 'End' and no 'FOAM FATAL'.
Then one step of 1e-5 s with the catalyst's real heat capacity (1000 J/(kg K)) and the
fvOption's default 'temperature coupled': the written R1 equals libbfbchem's coupled cell
step (bfbchem_cell_advance_coupled, called here through ctypes) for this cell's catalyst,
its heat capacity and n_p h A with Nu = 2 (Ranz-Marshall at zero slip) and the gas's
libbfbchem conductivity, within 1e-4 (the two gases' molar masses differ by ~2e-5); the
adiabatic-gas step differs from it by more than 0.5%.
usage: adiabaticBox.py [--keep DIR]"""
import argparse
import ctypes
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish, read_scalar_field, solver_log_lines  # noqa: E402
from foamthermo import ATOMS, R_FOAM, SPECIES, cp, ha, read_thermo  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "adiabaticBox")
FEED_X = "CO=0.2,H2=0.6,Ar=0.2"
N_CELLS = 8
V_CELL = (0.5e-3) ** 3                      # m3, system/blockMeshDict
T0, P0 = 673.0, 101325.0                    # 0/T, 0/p
N_P, D_P, RHO_P, C_P = 512, 1.25e-4, 1680.0, 1e-3   # DEM/in.liggghts
C_BED = N_P * RHO_P * math.pi / 6 * D_P**3 * C_P     # J/K
# (CFD step s, end time s, write every N steps): the reaction is over in ~5 ms
RUNS = [(1e-4, 0.03, 50), (2e-5, 0.03, 250)]


def parse_log(path):
    """Per step (time, gas H, particles mcT, min T, max T); whether 'End' and a fatal error appear."""
    steps = []
    text = open(path, errors="replace").read()
    for t, Tmin, Tmax, line in solver_log_lines(text):
        m = re.match(r"^energy balance: gas H (\S+) J, particles mcT (\S+) J", line)
        if m:
            steps.append((t, float(m.group(1)), float(m.group(2)), Tmin, Tmax))
    ended = re.search(r"^End\s*$", text, re.M) is not None
    return steps, ended, "FOAM FATAL" in text


def time_dirs(case):
    return sorted((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d) and float(d) > 0), key=float)


def element_totals(thermo, eps, rho, Y):
    """Moles of C, H, O, Ar in the gas, sum over cells of eps rho Y_k V w_ek/W_k."""
    E = np.zeros(4)
    for s in SPECIES:
        n = (eps * rho * Y[s] * V_CELL).sum() / (thermo[s][0] * 1e-3)
        E += n * np.array(ATOMS[s])
    return E


def equilibrium(T, p):
    out = subprocess.run(["bfbChem", "equilibrium", "--adiabatic", "-T", "%.10g" % T, "-p", "%.10g" % p,
                          "-X", FEED_X, "--json"], stdout=subprocess.PIPE, universal_newlines=True, check=True)
    return json.loads(out.stdout)


def run(case, dt, end, every, thermo_holder):
    t0 = time.time()
    p = subprocess.run(["./Allrun", "-dt", repr(dt), "-endTime", repr(end), "-writeEvery", str(every)], cwd=case)
    wall = time.time() - t0
    tag = "dt=%g" % dt
    if not check(p.returncode == 0, "%s: the case ran (%.1f s wall)" % (tag, wall)):
        return
    steps, ended, fatal = parse_log(os.path.join(case, "log.bfbReactingDEMFoam"))
    check(ended and not fatal and len(steps) == int(round(end / dt)),
          "%s: log reports 'End', no 'FOAM FATAL', %d energy-balance lines" % (tag, len(steps)))
    thermo = thermo_holder.setdefault("thermo", read_thermo(os.path.join(case, "constant")))
    W = {s: thermo[s][0] for s in SPECIES}

    # Initial state from 0/ with OpenFOAM's perfect gas: rho = p W/(R T)
    Y0 = {s: read_scalar_field(os.path.join(case, "0", s), N_CELLS) for s in SPECIES}
    W0 = 1 / sum(Y0[s] / W[s] for s in SPECIES)
    rho0 = P0 * W0 / (R_FOAM * T0)
    times = time_dirs(case)
    last = times[-1]
    F = {t: {n: read_scalar_field(os.path.join(case, t, n), N_CELLS)
             for n in SPECIES + ["T", "p", "rho", "voidfraction"]} for t in times}
    L = F[last]
    eps = L["voidfraction"]
    eps_fixed = max(np.abs(F[t]["voidfraction"] - eps).max() for t in times)
    check(abs(eps.mean() - (1 - math.pi / 6)) < 1e-12 and eps_fixed == 0,
          "%s: eps_g = %.12f = 1 - pi/6 in every cell, unchanged at the %d written times"
          % (tag, eps.mean(), len(times)))
    finite = all(np.all(np.isfinite(F[t][n])) for t in times for n in F[t])
    ymin = min(F[t][s].min() for t in times for s in SPECIES)
    ysum = max(np.abs(sum(F[t][s] for s in SPECIES) - 1).max() for t in times)
    check(finite and ymin >= 0 and ysum < 1e-12,
          "%s: no NaN, Y >= 0 (min %.2e), |sum Y - 1| = %.1e at the written times" % (tag, ymin, ysum))

    # Total enthalpy, gas (sensible + formation) + particles, at every step vs the start
    m_gas0 = (eps * rho0 * V_CELL).sum()
    H0 = m_gas0 * sum(Y0[s][0] * ha(thermo, s, T0) for s in SPECIES) + C_BED * T0
    H = np.array([g + q for _, g, q, _, _ in steps])
    drift = np.abs(H - H0).max() / abs(H0)
    released = abs(((eps * L["rho"] * V_CELL) * sum((L[s] - Y0[s]) * ha(thermo, s, 298.15)
                                                      for s in SPECIES)).sum())
    check(drift < 1e-8, "%s: total enthalpy conserved: max |H - H0|/|H0| = %.2e over %d steps (< 1e-8); "
          "%.2e of the heat of reaction %.3e J (H0 = %.6e J)"
          % (tag, drift, len(steps), np.abs(H - H0).max() / released, released, H0))

    # Elements, initial (0/) vs final
    E0 = element_totals(thermo, eps, np.full(N_CELLS, rho0), Y0)
    E1 = element_totals(thermo, eps, L["rho"], L)
    err = np.abs(E1 / E0 - 1)
    check(err.max() < 1e-10, "%s: elements conserved: relative change C %.1e, H %.1e, O %.1e, Ar %.1e (< 1e-10)"
          % (tag, *err))

    # The end state vs bfbChem's (h, p_final) equilibrium
    p_end = L["p"].mean()
    T_end = L["T"].mean()
    check(np.ptp(L["p"]) < 1e-9 * p_end and np.ptp(L["T"]) < 1e-9 * T_end,
          "%s: final state uniform: p %.6f Pa (spread %.1e), T %.6f K (spread %.1e)"
          % (tag, p_end, np.ptp(L["p"]), T_end, np.ptp(L["T"])))
    # The bed's share: the gas ends with h_feed(T0) - C_bed (T_end - T0)/m_gas
    h_target = sum(Y0[s][0] * ha(thermo, s, T0) for s in SPECIES) - C_BED * (T_end - T0) / m_gas0
    T_start = T0
    for _ in range(20):    # Newton on h_feed(T) = h_target
        hf = sum(Y0[s][0] * ha(thermo, s, T_start) for s in SPECIES)
        T_start -= (hf - h_target) / sum(Y0[s][0] * cp(thermo, s, T_start) for s in SPECIES)
    eq = equilibrium(T_start, p_end)
    n_end = {s: L[s].mean() / W[s] for s in SPECIES}
    X_end = {s: n_end[s] / sum(n_end.values()) for s in SPECIES}
    dX = {s: X_end[s] - eq["Ar" if s == "AR" else s] for s in SPECIES}
    worst = max(abs(v) for v in dX.values())
    check(worst < 1e-3 and abs(T_end - eq["T_K"]) < 1.0,
          "%s: final state = bfbChem equilibrium --adiabatic -T %.4f -p %.1f: max |dX| = %.2e (< 1e-3; %s), "
          "T %.3f K vs %.3f K" % (tag, T_start, p_end, worst,
                                  ", ".join("%s %+.1e" % (s, dX[s]) for s in SPECIES), T_end, eq["T_K"]))
    # Converged: the last two written times agree
    if len(times) > 1:
        prev = F[times[-2]]
        change = max(np.abs(prev[s] - L[s]).max() for s in SPECIES)
        check(change < 1e-8, "%s: steady at the end: max |dY| between t = %s and %s s: %.1e"
              % (tag, times[-2], last, change))

    # The bed follows the gas: its mean temperature (its m c T over C_bed) stays within
    # the gas's temperature range (it exchanges heat with nothing else)
    Tp = np.array([q for _, _, q, _, _ in steps]) / C_BED
    Tg_max = max(s[4] for s in steps)
    check(Tp.min() > T0 - 1 and Tp.max() < Tg_max + 1,
          "%s: mean particle temperature within the gas's range [%.0f, %.1f] K (+-1 K): min %.4g K, max %.4g K"
          % (tag, T0, Tg_max, Tp.min(), Tp.max()))
    print("%s: %d steps, %.1f s wall; T %.0f -> %.3f K, p %.0f -> %.1f Pa; CO conversion %.2f%%"
          % (tag, len(steps), wall, T0, T_end, P0, p_end,
             100 * (1 - (eps * L["rho"] * L["CO"]).sum() / (eps * rho0 * Y0["CO"]).sum())))


def coupled_step_reference(eps, dt, cp_p, adiabatic=False):
    """R1 (kmol/(m3 s), per total volume) of one cell over dt from libbfbchem: the feed at
    T0, P0 with this cell's catalyst, its heat capacity cp_p and the n_p h A of fixed
    particles (Nu = 2), gas and catalyst starting at T0."""
    lib = ctypes.CDLL(os.path.join(os.environ["BFB_BUILD_DIR"], "lib", "libbfbchem.so"))
    D6 = ctypes.c_double * 6
    chem = ctypes.c_void_p()
    assert lib.bfbchem_create(ctypes.byref(chem), None, None, None) == 0
    assert lib.bfbchem_set_tolerances(chem, ctypes.c_double(1e-8), ctypes.c_double(1e-14)) == 0
    X = D6(0.2, 0.6, 0, 0, 0, 0.2)
    Y = D6()
    assert lib.bfbchem_X_to_Y(chem, X, Y) == 0

    class Props(ctypes.Structure):
        _fields_ = [(n, ctypes.c_double) for n in ("M", "rho", "cp", "h", "hs", "s", "g", "mu", "mu_wilke",
                                                      "lam")] + [("D", ctypes.c_double * 6)]
    props = Props()
    assert lib.bfbchem_mixture_props(chem, ctypes.c_double(T0), ctypes.c_double(P0), X, ctypes.byref(props)) == 0
    cat = RHO_P * (1 - eps) / eps                               # kg/m3 of gas
    hA = (N_P / N_CELLS) * 2.0 * props.lam * math.pi * D_P / V_CELL / eps   # W/(m3 K) of gas
    T, Tc = ctypes.c_double(T0), ctypes.c_double(T0)
    lib.bfbchem_molar_mass.restype = ctypes.c_double
    if adiabatic:
        rc = lib.bfbchem_cell_advance(chem, ctypes.byref(T), ctypes.c_double(P0), Y, ctypes.c_double(cat),
                                      ctypes.c_double(dt), 1, None)
    else:
        rc = lib.bfbchem_cell_advance_coupled(chem, ctypes.byref(T), ctypes.byref(Tc), ctypes.c_double(P0), Y,
                                              ctypes.c_double(cat), ctypes.c_double(cp_p * cat),
                                              ctypes.c_double(hA), ctypes.c_double(dt), None)
    assert rc == 0
    xi1 = Y[2] / lib.bfbchem_molar_mass(chem, 2)                # mol CH4 per kg gas
    lib.bfbchem_free(chem)
    return 1e-3 * eps * props.rho * xi1 / dt, hA


def coupled_first_step(work):
    """The fvOption's coupled cell integration in the solver, against libbfbchem."""
    case = os.path.join(work, "adiabaticBoxCoupled")
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    for name, old, new in (("DEM/in.liggghts", "thermalCapacity peratomtype 1e-3", "thermalCapacity peratomtype 1000"),
                           ("constant/fvOptions", "    temperature     adiabatic;\n", "    particleHeatCapacity 1000;\n")):
        path = os.path.join(case, name)
        text = open(path).read()
        assert old in text, "%s: '%s' not found" % (name, old.strip())
        with open(path, "w") as f:
            f.write(text.replace(old, new))
    dt = 1e-5
    p = subprocess.run(["./Allrun", "-dt", repr(dt), "-endTime", repr(dt), "-writeEvery", "1"], cwd=case)
    if not check(p.returncode == 0, "coupled: one step ran"):
        return
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    check("temperature coupled" in log, "coupled: the fvOption's default is 'temperature coupled'")
    t = time_dirs(case)[0]
    R1 = read_scalar_field(os.path.join(case, t, "R1"), N_CELLS)
    eps = 1 - math.pi / 6
    ref, hA = coupled_step_reference(eps, dt, 1000.0)
    adiabatic, _ = coupled_step_reference(eps, dt, 1000.0, adiabatic=True)
    err = np.abs(R1 / ref - 1).max()
    check(err < 1e-4, "coupled: R1 = %.8g kmol/(m3 s) in every cell, libbfbchem's coupled cell step %.8g "
          "(h A %.4g W/(m3 K) of gas), max relative difference %.1e (< 1e-4)" % (R1.mean(), ref, hA, err))
    check(abs(adiabatic / ref - 1) > 5e-3, "coupled: the adiabatic gas alone would give %.8g (%+.2f%%)"
          % (adiabatic, 100 * (adiabatic / ref - 1)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_adiabaticBox_")
    case = os.path.join(work, "adiabaticBox")
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    holder = {}
    for dt, end, every in RUNS:
        run(case, dt, end, every, holder)
    coupled_first_step(work)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
