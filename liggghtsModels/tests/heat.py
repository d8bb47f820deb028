#!/usr/bin/python3
"""Integration tests of fix heat/gran/bfb: real LIGGGHTS runs through liggghtsBFB.

usage: heat.py <check> --launcher PATH [--workdir DIR]
checks: twobody liggghts radiation energy errors exchange simd stiffness

Expected values are computed here from closed forms (not from the code under test):
two bodies joined by a conductance H relax as dT(t) = dT0 exp(-H (1/C1 + 1/C2) t), with
H = 4 k1 k2/(k1+k2) R_c and R_c from the sphere intersection (NOTES.md item 3); a body
radiating to T_env follows t(T) = [ln((Te+T)/(Te-T)) + 2 atan(T/Te)]/(4 a Te^3) + const.
"""
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "inputs")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import check, run_check_from_command_line, run_liggghts  # noqa: E402
RADIUS, DENSITY, KP = 0.0625e-3, 1680.0, 10.0  # Table 2
MASS = 4.0 / 3.0 * math.pi * RADIUS**3 * DENSITY
SIGMA = 5.670374419e-8
DT = 5e-8



def run(a, workdir, variables, infile, np_ranks=1, expect_ok=True):
    return run_liggghts(a.launcher, os.path.join(INPUTS, infile), workdir, variables, np_ranks, expect_ok)


def read_dump(path):
    """{timestep: array (rows sorted by id)} of a 'dump custom' file."""
    frames, lines, k = {}, open(path).read().split("\n"), 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            rows = [list(map(float, l.split())) for l in lines[k + 9:k + 9 + n]]
            d = np.array(rows)
            frames[step] = d[np.argsort(d[:, 0])]
            k += 9 + n
        else:
            k += 1
    return frames


def contact_radius(ri, rj, l):
    x = (rj * rj - ri * ri + l * l) / (2.0 * l)  # NOTES.md item 3
    return math.sqrt(rj * rj - x * x)


def twobody(a):
    """Two fixed touching particles, contact conduction only; every N = 1, 10, 100."""
    x0, cp, t1, t2, steps = 6.24e-5, 10.0, 900.0, 300.0, 2000
    l = 2 * x0
    h = 2.0 * KP * contact_radius(RADIUS, RADIUS, l)  # 4 k k/(k+k) R_c
    lam = h * 2.0 / (MASS * cp)
    print("two bodies: H = %.6e W/K, lambda = %.6e 1/s, lambda t_end = %.3f" % (h, lam, lam * steps * DT))
    for integration in ("exact", "euler"):
        for n in (1, 10, 100):
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="twobody_%s_%d_" % (integration, n))
            fix = ("fix heat all heat/gran/bfb initial_temperature 300 conduction yes every %d integration %s"
                   % (n, integration))
            run(a, wd, dict(x0=x0, T1=t1, T2=t2, steps=steps, dumpEvery=100, heatFix=fix,
                            capFix="fix ftca all property/global thermalCapacity peratomtype %g" % cp),
                "in.heatPair")
            fr = read_dump(os.path.join(wd, "temps.dump"))
            err, err_discrete, energy = 0.0, 0.0, 0.0
            for step, d in fr.items():
                dT = d[0, 1] - d[1, 1]
                exact = (t1 - t2) * math.exp(-lam * step * DT)
                err = max(err, abs(dT / exact - 1))
                # Euler with the fluxes held N steps: dT_k = dT0 (1 - lambda N dt)^(k/N)
                disc = (t1 - t2) * (1 - lam * n * DT) ** (step / n) if integration == "euler" else exact
                err_discrete = max(err_discrete, abs(dT / disc - 1))
                energy = max(energy, abs((d[0, 1] + d[1, 1]) / (t1 + t2) - 1))
            if integration == "exact":
                check(err < 1e-6, "two bodies, every %d (exact pair step): dT vs analytic exponential, "
                      "max relative error %.2e (< 1e-6)" % (n, err))
            else:
                print("INFO two bodies, every %d, integration euler: error vs exponential %.2e" % (n, err))
                check(err_discrete < 1e-10, "two bodies, every %d (euler): equals (1 - lambda N dt)^k within %.2e"
                      % (n, err_discrete))
            check(energy < 1e-13, "two bodies, every %d (%s): T1 + T2 conserved within %.1e" % (n, integration, energy))


BED_STEPS = 5000


def liggghts(a):
    """Contact conduction against LIGGGHTS's own fix heat/gran/conduction, packed bed."""
    fixes = {
        "liggghts": "fix heat all heat/gran/conduction initial_temperature 300",
        "compat": "fix heat all heat/gran/bfb initial_temperature 300 conduction yes contact_radius liggghts "
                  "integration euler",
        "paper": "fix heat all heat/gran/bfb initial_temperature 300 conduction yes contact_radius paper "
                 "integration euler",
    }
    res = {}
    for name, fix in fixes.items():
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="liggghts_%s_" % name)
        run(a, wd, dict(heatFix=fix, steps=BED_STEPS, dumpEvery=500), "in.heatBed")
        res[name] = read_dump(os.path.join(wd, "temps.dump"))
    steps = sorted(res["liggghts"])
    ref0 = res["liggghts"][steps[0]][:, 1]
    worst, moved = 0.0, 0.0
    for s in steps:
        r, c = res["liggghts"][s], res["compat"][s]
        check(np.array_equal(r[:, 0], c[:, 0]), "liggghts: same atoms at step %d" % s) if s == steps[-1] else None
        worst = max(worst, np.max(np.abs(c[:, 1] / r[:, 1] - 1)))
        moved = max(moved, np.max(np.abs(r[:, 1] - ref0)))
    check(moved > 10.0, "liggghts: heat flows (max temperature change %.1f K over %d steps)" % (moved, BED_STEPS))
    check(worst < 1e-10, "liggghts: 'contact_radius liggghts' reproduces heat/gran/conduction, max relative "
          "temperature difference %.2e over %d steps (< 1e-10)" % (worst, BED_STEPS))
    # The paper's R_c against LIGGGHTS's sqrt(A) = sqrt(pi) R_c: in the first step (same
    # state), every atom's heatFlux is smaller by exactly sqrt(pi).
    flux = {}
    for name in ("liggghts", "paper"):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="liggghts_flux_%s_" % name)
        run(a, wd, dict(heatFix=fixes[name], steps=1, dumpEvery=1, dumpCols="f_Temp f_heatFlux",
                        dumpFormat="'%d %.17g %.17g'"), "in.heatBed")
        flux[name] = read_dump(os.path.join(wd, "temps.dump"))[1][:, 2]
    sel = np.abs(flux["liggghts"]) > 1e-12 * np.max(np.abs(flux["liggghts"]))
    ratio = flux["liggghts"][sel] / flux["paper"][sel]
    dev = np.max(np.abs(ratio / math.sqrt(math.pi) - 1))
    # To round-off: R_c^2 of a light contact (overlap delta) is a small difference, (d - l)
    # in LIGGGHTS's product form, (d^2 - l^2) in the fix's form for equal spheres, and
    # carries a relative rounding of about eps d/delta, which the two round differently
    # (seen: 1.9e-12 on this bed).
    check(sel.sum() > 100 and dev < 1e-10,
          "liggghts: the paper's form conducts sqrt(pi) less: heatFlux ratio on %d atoms = sqrt(pi) within %.1e "
          "(< 1e-10)" % (sel.sum(), dev))
    # and over the run the paper's bed stays further from equilibrium
    last = steps[-1]
    spread = {k: np.std(res[k][last][:, 1]) for k in ("liggghts", "paper")}
    print("INFO liggghts vs paper: temperature standard deviation after %d steps %.2f K vs %.2f K"
          % (last, spread["liggghts"], spread["paper"]))


def radiation(a):
    """One particle relaxing to a constant T_env: dT/dt = a (Te^4 - T^4)."""
    t0, te, cp, e = 1000.0, 500.0, 1.0, 0.7
    coef = e * SIGMA * 4 * math.pi * RADIUS**2 / (MASS * cp)
    tau = 1.0 / (4 * coef * te**3)
    dt, steps = tau / 2e6, 2000000  # lambda dt = 5e-7 at T_env: explicit Euler, error ~ 2e-7
    fix = "fix heat all heat/gran/bfb initial_temperature 300 radiation yes emissivity %g tenv %g" % (e, te)
    # q_rad is computed in the pass that advances T, or, when fix bfb/exchange reads the held
    # fluxes in post_force (here with hA = 0: it adds nothing), before it: the same numbers
    dumps = {}
    exchange = "fix exchange all bfb/exchange momentum no heat yes hA 0 gas_temperature 300 particles fixed"
    for label, fixes in (("alone", fix), ("before the exchange fix", 'if "1 > 0" then "%s" "%s"' % (fix, exchange))):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="radiation_")
        run(a, wd, dict(T0=t0, cp=cp, dt=dt, steps=steps, dumpEvery=100000, heatFix=fixes), "in.heatSingle")
        dumps[label] = open(os.path.join(wd, "temps.dump")).read()
    check(dumps["alone"] == dumps["before the exchange fix"], "radiation: T(t) identical to the last digit with "
          "q_rad computed in the pass that advances T and before fix bfb/exchange's post_force")
    fr = read_dump(os.path.join(wd, "temps.dump"))

    def time_of(temp):
        return (math.log((te + temp) / (temp - te)) + 2 * math.atan(temp / te)) / (4 * coef * te**3)

    def temp_at(t):
        lo, hi = te * (1 + 1e-15), t0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if time_of(mid) - time_of(t0) < t:
                hi = mid
            else:
                lo = mid
        return 0.5 * (lo + hi)

    worst = 0.0
    for step, d in sorted(fr.items()):
        exact = temp_at(step * dt)
        worst = max(worst, abs(d[0, 1] / exact - 1))
    last = max(fr)
    print("INFO radiation: T %.3f K -> %.6f K (T_env %g K) over %.2f tau" % (t0, fr[last][0, 1], te, last * dt / tau))
    check(worst < 1e-6, "radiation: T(t) vs the closed-form solution, max relative error %.2e (< 1e-6)" % worst)


ENERGY_STEPS = 100000


def energy(a):
    """Adiabatic packed bed, all modes on, T_env = the bed's own mean: sum m c T constant."""
    fix = ("fix heat all heat/gran/bfb initial_temperature 300 conduction yes pgp yes gas_conductivity 0.1 "
           "radiation yes emissivity 0.7 tenv mean")
    cols = "f_Temp f_q_pp f_q_pgp f_q_rad f_nContacts"
    fmt = "'%d %.17g %.17g %.17g %.17g %.17g %g'"
    c = MASS * 1000.0
    final = {}
    # newton on (other half lists for LIGGGHTS; the same pairs for the fix's own list) is checked
    # on a quarter of the run
    for label, ranks, newton, nsteps in (("serial", 1, "off", ENERGY_STEPS), ("2 ranks", 2, "off", ENERGY_STEPS),
                                         ("2 ranks newton on", 2, "on", ENERGY_STEPS // 4)):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="energy_%d_%s_" % (ranks, newton))
        # LIGGGHTS's granular pair style allows newton on only without contact history
        run(a, wd, dict(heatFix=fix, steps=nsteps, dumpEvery=ENERGY_STEPS // 4, dumpCols=cols, dumpFormat=fmt,
                        newton=newton, tangential="history" if newton == "off" else "no_history"),
            "in.heatBed", np_ranks=ranks)
        fr = read_dump(os.path.join(wd, "temps.dump"))
        steps = sorted(fr)
        e0 = c * np.sum(fr[steps[0]][:, 1])
        drift = max(abs(c * np.sum(fr[s][:, 1]) / e0 - 1) for s in steps)
        spread = np.ptp(fr[steps[-1]][:, 1])
        check(drift < 1e-10, "energy, %s, newton %s: sum m c T constant within %.2e over %d steps (< 1e-10); "
              "final temperature spread %.1f K" % (label, newton, drift, nsteps, spread))
        for k, name in ((2, "q_pp"), (3, "q_pgp"), (4, "q_rad")):
            q = fr[steps[-1]][:, k]
            rel = abs(np.sum(q)) / np.sum(np.abs(q))
            check(rel < 1e-12, "energy, %s: |sum %s| / sum |%s| = %.1e (antisymmetric pairs; radiation to the "
                  "bed's mean)" % (label, name, name, rel))
        check(np.mean(fr[steps[-1]][:, 5]) > 4, "energy, %s: %.1f contacts per particle"
              % (label, np.mean(fr[steps[-1]][:, 5])))
        final[label] = fr
    for label in ("2 ranks",):  # newton on runs other mechanics (no tangential history)
        last = max(final[label])
        diff = np.max(np.abs(final[label][last][:, 1] / final["serial"][last][:, 1] - 1))
        check(diff < 1e-9, "energy: %s at step %d equals the serial temperatures within %.1e" % (label, last, diff))


def simd(a):
    """'simd yes' (four pairs at a time on AVX2 CPUs) gives bit-identical results to 'simd no'."""
    fix = ("fix heat all heat/gran/bfb initial_temperature 300 conduction yes pgp yes gas_conductivity 0.1 "
           "radiation yes emissivity 0.7 tenv mean simd %s")
    cols = "f_Temp f_q_pp f_q_pgp f_nContacts"
    fmt = "'%d %.17g %.17g %.17g %g'"
    dumps = {}
    for setting in ("yes", "no"):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="simd_%s_" % setting)
        run(a, wd, dict(heatFix=fix % setting, steps=2000, dumpEvery=500, dumpCols=cols, dumpFormat=fmt), "in.heatBed")
        dumps[setting] = open(os.path.join(wd, "temps.dump")).read()
    fr = read_dump(os.path.join(wd, "temps.dump"))
    moved = np.max(np.abs(fr[max(fr)][:, 1] - fr[min(fr)][:, 1]))
    check(dumps["yes"] == dumps["no"], "simd: Temp, q_pp, q_pgp, nContacts of 1000 particles over 2000 steps "
          "identical to the last digit with 'simd yes' and 'simd no' (largest change of T %.2f K)" % moved)


def errors(a):
    """Bad input: each is a LIGGGHTS error naming the fix and the keyword."""
    base = "fix heat all heat/gran/bfb initial_temperature 300 "
    cases = [
        ("missing thermalCapacity", dict(heatFix=base + "conduction yes", capFix='print "none"'),
         ["thermalCapacity"]),
        ("missing thermalConductivity", dict(heatFix=base + "conduction yes", condFix='print "none"'),
         ["conduction", "thermalConductivity"]),
        ("negative conductivity", dict(heatFix=base + "conduction yes",
                                       condFix="fix ftco all property/global thermalConductivity peratomtype -1."),
         ["thermalConductivity", "conduction", ">= 0"]),
        ("negative gas conductivity", dict(heatFix=base + "pgp yes gas_conductivity -0.1"), ["gas_conductivity"]),
        ("negative emissivity", dict(heatFix=base + "radiation yes emissivity -0.5 tenv 600"), ["emissivity"]),
        ("emissivity above 1", dict(heatFix=base + "radiation yes emissivity 1.5 tenv 600"), ["emissivity"]),
        ("unknown keyword", dict(heatFix=base + "conduction yes restitution 0.9"), ["unknown keyword 'restitution'"]),
        ("missing gas conductivity property", dict(heatFix=base + "pgp yes gas_conductivity atom kappaGas"),
         ["gas_conductivity", "kappaGas"]),
        ("missing T_env property", dict(heatFix=base + "radiation yes tenv atom bfbTenv"), ["tenv", "bfbTenv"]),
        ("pgp without gas conductivity", dict(heatFix=base + "pgp yes"), ["gas_conductivity"]),
        ("radiation without tenv", dict(heatFix=base + "radiation yes"), ["tenv"]),
        ("every 0", dict(heatFix=base + "conduction yes every 0"), ["every"]),
        ("simd not yes or no", dict(heatFix=base + "conduction yes simd avx2"), ["simd", "'yes' or 'no'"]),
        ("no initial temperature", dict(heatFix="fix heat all heat/gran/bfb conduction yes"), ["initial_temperature"]),
        ("parameter of a mode that is off", dict(heatFix=base + "emissivity 0.5"), ["emissivity", "radiation yes"]),
        ("with fix heat/gran", dict(heatFix=base + "conduction yes"), ["heat/gran", "transportequation"]),
        ("stiffness_reference without conduction", dict(heatFix=base + "stiffness_reference 1000"),
         ["stiffness_reference", "conduction yes"]),
        ("stiffness_reference not > 0", dict(heatFix=base + "conduction yes stiffness_reference -5"),
         ["stiffness_reference"]),
    ]
    for what, variables, words in cases:
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="errors_")
        v = dict(x0=6.24e-5, T1=900, T2=300, steps=10)
        v.update(variables)
        if what == "with fix heat/gran":
            # LIGGGHTS's heat/gran after ours: its transportequation/scalar integrates Temp too
            with open(os.path.join(INPUTS, "in.heatPair")) as f:
                src = f.read().replace("${heatFix}\n", "${heatFix}\nfix hg all heat/gran initial_temperature 300\n")
            path = os.path.join(wd, "in.both")
            with open(path, "w") as f:
                f.write(src)
            p = run(a, wd, v, path, expect_ok=False)
        else:
            p = run(a, wd, v, "in.heatPair", expect_ok=False)
        err = [l for l in p.stdout.splitlines() if "ERROR" in l]
        msg = err[0] if err else "(no error)"
        ok = p.returncode != 0 and bool(err) and "heat/gran/bfb" in msg and all(w in msg for w in words)
        check(ok, "error, %s: %s" % (what, msg.strip()[:200]))


def exchange(a):
    """With fix bfb/exchange (convection q_gp): Temp integrated once, q_gp not counted twice.

    Apart: each particle follows T_g + (T0 - T_g) exp(-t/tau) exactly, tau = m c/hA.
    Touching, with conduction: the bed's heat content rises by exactly the heat the
    exchange fix reports having given (f_exch[4])."""
    c, tau, dt, steps, tg = 1000.0, 1e-4, 1e-6, 300, 673.0
    ha = MASS * c / tau
    fix = "fix heat all heat/gran/bfb initial_temperature 300 conduction yes q_gp yes"
    for x0, what in ((1e-4, "apart"), (6.24e-5, "touching")):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="exchange_%s_" % what)
        p = run(a, wd, dict(x0=x0, T1=600, T2=500, Tg=tg, hA="%.17g" % ha, dt=dt, steps=steps, heatFix=fix),
                "in.heatExchange")
        rows = [l.split() for l in p.stdout.splitlines() if len(l.split()) == 3 and l.split()[0].isdigit()]
        q, e0, e1 = float(rows[-1][1]), float(rows[-2][2]), float(rows[-1][2])
        d = read_dump(os.path.join(wd, "temps.dump"))[steps]
        if what == "apart":
            exact = [tg + (t0 - tg) * math.exp(-steps * dt / tau) for t0 in (600.0, 500.0)]
            err = max(abs(d[k, 1] / exact[k] - 1) for k in range(2))
            check(err < 1e-12, "exchange, apart: T(t) = T_g + (T0 - T_g) exp(-t/tau) within %.1e" % err)
        else:
            check(np.all(d[:, 3] != 0.0), "exchange, touching: contact conduction is on (q_pp = %.3e W)" % d[0, 3])
        bal = abs((e1 - e0) / q - 1)
        check(bal < 1e-12, "exchange, %s: heat content gain = heat from the exchange fix within %.1e "
              "(%.4e J; q counted once)" % (what, bal, q))
        check(np.all(d[:, 2] > 0.0), "exchange, %s: q_gp diagnostic recorded (%.4e, %.4e W)" % (what, d[0, 2], d[1, 2]))


def stiffness(a):
    """'stiffness_reference': a gravity-loaded packed bed settled at k_n 10 N/m, its contact
    conduction with the contact radius of k_n 1000 N/m, against the same bed settled at
    1000 N/m: the heat flow through the bed's mid-plane (the q_pp of the upper half's
    atoms) within 2%; without the correction the soft bed conducts about
    (1000/10)^(1/2) = 10 times more."""
    fix = "fix heat all heat/gran/bfb initial_temperature 300 conduction yes integration euler"
    runs = {"stiff": (1000.0, fix), "soft": (10.0, fix),
            "soft corrected": (10.0, fix + " stiffness_reference 1000")}
    flow = {}
    for name, (kn, heat_fix) in runs.items():
        # t_col/50 (the tutorials' guard), settled for 2 ms (about 70 t_col at 10 N/m)
        t_col = math.pi * math.sqrt(0.5 * MASS / kn)
        dt = t_col / 50.0
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="stiffness_%s_" % name.replace(" ", "_"))
        # the column's slowest mode, 24 layers: omega_1 = pi/(2 24) (k_n/m)^(1/2); damped
        # critically, it relaxes in 1/omega_1 (0.2 ms at 10 N/m)
        omega1 = math.pi / 48.0 * math.sqrt(kn / MASS)
        run(a, wd, dict(kn=kn, heatFix=heat_fix, dt=dt, gamma=2.0 * MASS * omega1, settleSteps=int(round(float(os.environ.get("BFB_SETTLE", "2e-3")) / dt))), "in.stiffnessBed")
        blocks = read_dump(os.path.join(wd, "flux.dump"))
        last = blocks[max(blocks)]  # the step after the temperatures were set: id, y, q_pp
        y, q = last[:, 1], last[:, 2]
        mid = 0.5 * y.max()
        flow[name] = q[y > mid].sum()
        print("INFO stiffness %s: k_n %g N/m, dt %.3g s, %d atoms, %d conducting, heat flow through the "
              "mid-plane %.6g W" % (name, kn, dt, len(y), np.count_nonzero(q), flow[name]))
    ratio = flow["soft corrected"] / flow["stiff"]
    inflated = flow["soft"] / flow["stiff"]
    check(flow["stiff"] > 0 and abs(ratio - 1) < 0.02,
          "stiffness_reference 1000 at k_n 10: the mid-plane heat flow is %.4f of k_n 1000's (within 2%%)" % ratio)
    check(6 < inflated < 14, "without it the soft bed conducts %.2f times more (about (1000/10)^(1/2) = 10)"
          % inflated)


def main():
    run_check_from_command_line({"twobody": twobody, "liggghts": liggghts, "radiation": radiation, "energy": energy,
     "errors": errors, "exchange": exchange, "simd": simd, "stiffness": stiffness}, "bfb_heat_")


if __name__ == "__main__":
    main()
