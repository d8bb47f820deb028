#!/usr/bin/python3
"""Integration tests of fix bfb/exchange: real liggghtsBFB runs.

usage: exchange.py <check> --launcher PATH [--workdir DIR]
checks: momentum gravity explicit heat noise errors

Expected values are closed forms of m dv/dt = K (u - v) + m g and of
m c dT/dt = hA (T_g - T), computed here, not by the code under test."""
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "inputs")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import check, run_check_from_command_line, run_liggghts  # noqa: E402
MASS = 4.0 / 3.0 * math.pi * 0.0625e-3**3 * 1680.0  # kg, the paper's particle
U_GAS = np.array([0.1, 0.2, -0.05])                   # m/s, in in.exchangeMomentum
V0 = np.array([1.0, -1.0, 0.5])
TAU = 1e-4                                            # s, the relaxation time tested



def run(a, infile, variables, expect_ok=True, text=None):
    wd = tempfile.mkdtemp(dir=a.workdir, prefix=os.path.basename(infile) + "_")
    path = os.path.join(INPUTS, infile)
    if text is not None:
        path = os.path.join(wd, "in.modified")
        with open(path, "w") as f:
            f.write(text)
    p = run_liggghts(a.launcher, path, wd, variables, expect_ok=expect_ok, timeout=600)
    data = None
    if os.path.exists(os.path.join(wd, "trajectory.txt")):
        data = np.atleast_2d(np.loadtxt(os.path.join(wd, "trajectory.txt")))
    return p, data


def momentum_case(a, ratio, g, integrator="exact", steps=None):
    K = MASS / TAU
    dt = ratio * TAU
    steps = steps or max(20, int(round(10.0 / ratio)))
    return run(a, "in.exchangeMomentum", dict(K="%.17g" % K, dt="%.17g" % dt, steps=steps, g=g,
                                              integrator=integrator))[1]


def momentum(a):
    """v(t) = u + (v0 - u) exp(-K t/m) to round-off, for dt/tau = 0.01, 1 and 100."""
    for ratio in (0.01, 1.0, 100.0):
        d = momentum_case(a, ratio, 0.0)
        t, v, J = d[:, 0], d[:, 1:4], d[:, 4:7]
        exact = U_GAS + (V0 - U_GAS) * np.exp(-t / TAU)[:, None]
        err = np.max(np.abs(v - exact)) / np.max(np.abs(V0 - U_GAS))
        check(err < 1e-12, "momentum dt/tau=%g: max |v - exact| / |v0 - u| = %.2e over %d steps (< 1e-12)"
              % (ratio, err, len(t)))
        # The impulse is the integral of K (u - v) dt = m (v - v0) here (no other force).
        J_exact = MASS * (exact - V0)
        errJ = np.max(np.abs(J - J_exact)) / np.max(np.abs(MASS * (V0 - U_GAS)))
        check(errJ < 1e-12, "momentum dt/tau=%g: accumulated impulse = integral of F dt, error %.2e" % (ratio, errJ))


def gravity(a):
    """Under gravity the particle reaches the terminal velocity u - m g/K exactly."""
    g = np.array([0.0, -9.81, 0.0])
    for ratio in (0.01, 1.0, 100.0):
        d = momentum_case(a, ratio, 9.81, steps=max(50, int(round(40.0 / ratio))))
        t, v, J = d[:, 0], d[:, 1:4], d[:, 4:7]
        v_inf = U_GAS + g * TAU  # u - m |g|/K, downwards
        exact = v_inf + (V0 - v_inf) * np.exp(-t / TAU)[:, None]
        err = np.max(np.abs(v - exact)) / np.max(np.abs(V0 - v_inf))
        check(err < 1e-12, "gravity dt/tau=%g: trajectory error %.2e (< 1e-12)" % (ratio, err))
        term = np.max(np.abs(v[-1] - v_inf)) / np.max(np.abs(v_inf))
        check(term < 1e-12, "gravity dt/tau=%g: terminal velocity (%.6e m/s down) reached, error %.2e"
              % (ratio, -v_inf[1], term))
        # the drag impulse: m (v - v0) minus what gravity gave, m g t
        J_exact = MASS * (v - V0) - MASS * g * t[:, None]
        errJ = np.max(np.abs(J - J_exact)) / np.max(np.abs(MASS * (V0 - v_inf)))
        check(errJ < 1e-12, "gravity dt/tau=%g: accumulated impulse = integral of F_drag dt, error %.2e"
              % (ratio, errJ))


def explicit(a):
    """For contrast: drag as an explicit force diverges at dt/tau = 3; exact does not."""
    # The explicit step multiplies v - u by (1 - dt/tau) = -2 per step (after the first): 64x in
    # 8 steps (more and the particle flies across the periodic box within a step).
    d = momentum_case(a, 3.0, 0.0, integrator="explicit", steps=8)
    dev = np.max(np.abs(d[:, 1:4] - U_GAS), axis=1)
    growth = dev[-1] / np.max(np.abs(V0 - U_GAS))
    check(growth > 30, "explicit dt/tau=3: |v - u| grew by %.1e in 8 steps (diverges)" % growth)
    d = momentum_case(a, 3.0, 0.0, steps=12)
    dev = np.max(np.abs(d[:, 1:4] - U_GAS), axis=1) / np.max(np.abs(V0 - U_GAS))
    check(dev[-1] < 10 * math.exp(-36), "exact dt/tau=3: |v - u| decayed by %.1e in 12 steps (exp(-36) = %.1e)"
          % (dev[-1], math.exp(-36)))


def heat(a):
    """T(t) = T_g + (T0 - T_g) exp(-hA t/(m c)), and the heat received is m c (T - T0)."""
    c, T0, Tg = 1000.0, 600.0, 673.0
    hA = MASS * c / TAU
    for ratio in (0.01, 1.0, 100.0):
        steps = max(20, int(round(10.0 / ratio)))
        _, d = run(a, "in.exchangeHeat", dict(hA="%.17g" % hA, dt="%.17g" % (ratio * TAU), steps=steps))
        t, T, Q = d[:, 0], d[:, 1], d[:, 2]
        exact = Tg + (T0 - Tg) * np.exp(-t / TAU)
        err = np.max(np.abs(T - exact)) / (Tg - T0)
        check(err < 1e-12, "heat dt/tau=%g: max |T - exact| / (Tg - T0) = %.2e (< 1e-12)" % (ratio, err))
        errQ = np.max(np.abs(Q - MASS * c * (T - T0))) / (MASS * c * (Tg - T0))
        check(errQ < 1e-12, "heat dt/tau=%g: accumulated heat = m c (T - T0), error %.2e" % (ratio, errQ))


def noise(a):
    """Fluctuation-dissipation: with u = 0 the velocity variance tends to the prescribed one."""
    variance = 1e-4  # m2/s2 per component
    for ratio in (0.1, 10.0):
        dt = ratio * TAU
        steps = int(round(60.0 / ratio))
        _, d = run(a, "in.exchangeNoise", dict(K="%.17g" % (MASS / TAU), dt="%.17g" % dt, steps=steps,
                                               variance=variance))
        t, s, n = d[:, 0], d[:, 1], d[:, 2]
        stride = max(1, int(round(1.0 / ratio)))   # samples about one tau apart
        late = (t > 10 * TAU)
        measured = np.mean(s[late][::stride] / (3 * n[late][::stride]))
        check(abs(measured / variance - 1) < 0.03,
              "noise dt/tau=%g: velocity variance %.4e vs %.4e prescribed, error %.2f%% (< 3%%)"
              % (ratio, measured, variance, 100 * (measured / variance - 1)))


def selfintegrate(a):
    """Without fix nve/sphere, bfb/exchange integrates the particles itself: the same
    exact relaxation, and with K = 0 the same collision (translation and rotation) as
    LIGGGHTS's own velocity Verlet."""
    base = open(os.path.join(INPUTS, "in.exchangeMomentum")).read()
    nve = "fix             integrate all nve/sphere\n"
    assert nve in base
    K = MASS / TAU
    v = dict(K="%.17g" % K, dt="%.17g" % TAU, steps=20, g=9.81, integrator="exact")
    _, with_nve = run(a, "in.exchangeMomentum", v)
    _, without = run(a, "in.exchangeMomentum", v, text=base.replace(nve, ""))
    diff = np.max(np.abs(with_nve[:, 1:] - without[:, 1:]) / np.maximum(np.abs(with_nve[:, 1:]), 1e-30))
    check(diff < 1e-12, "self-integration: same relaxation with and without nve/sphere, max relative "
          "difference %.1e (< 1e-12)" % diff)
    coll = open(os.path.join(INPUTS, "in.binaryCollision")).read()
    t_col = 2.91e-6
    cv = dict(e=0.9, mu=0.3, dt=t_col / 50, vn=0.01, vt=0.04, x0=0.0625e-3 + 5e-8, y0=0.04 * 4e-6, steps=300)
    _, ref = run(a, "in.binaryCollision", cv)
    own = coll.replace(nve, "fix             exchange all bfb/exchange\n")
    _, mine = run(a, "in.binaryCollision", cv, text=own)
    diff = np.max(np.abs(ref[:, 3:] - mine[:, 3:])) / np.max(np.abs(ref[:, 3:]))
    check(diff < 1e-9, "self-integration with K = 0: an oblique (rotating) collision as with nve/sphere, "
          "max difference %.1e of the velocity scale (< 1e-9)" % diff)


def errors(a):
    base = open(os.path.join(INPUTS, "in.exchangeMomentum")).read()
    line = "fix             exch all bfb/exchange integrator ${integrator} drag_coefficient ${K} gas_velocity 0.1 0.2 -0.05"
    assert line in base
    v = dict(K=1e-5, dt=1e-5, steps=2, g=0, integrator="exact")
    cases = [
        (base.replace(line, line + " pressure 1"), "unknown keyword 'pressure'"),
        (base.replace(line, line.replace("${K}", "-1")), "keyword 'drag_coefficient' needs a non-negative number"),
        (base.replace(line, line.replace("${integrator}", "euler")), "keyword 'integrator' takes 'exact' or 'explicit'"),
        (base.replace("fix             integrate all nve/sphere\n", "").replace(line, line + "\nfix integrate all nve/sphere"),
         "define it after the integrator"),
        (base.replace(line, line + " heat yes"), "'heat yes' needs a heat fix"),
        (base.replace(line, "fix exch all bfb/exchange gas_velocity 0.1 0.2"), "keyword 'gas_velocity' needs 3 value(s)"),
    ]
    for text, message in cases:
        p, _ = run(a, "in.exchangeMomentum", v, expect_ok=False, text=text)
        check(p.returncode != 0 and message in p.stdout, "bad input exits non-zero with: %s" % message)


def main():
    run_check_from_command_line({"momentum": momentum, "gravity": gravity, "explicit": explicit, "heat": heat, "noise": noise,
     "errors": errors, "selfintegrate": selfintegrate}, "bfb_exchange_")


if __name__ == "__main__":
    main()
