#!/usr/bin/python3
"""Integration tests of fix contact/lsd and the liggghtsBFB launcher: real LIGGGHTS runs.

usage: collisions.py <check> --launcher PATH [--liggghts PATH] [--workdir DIR]
checks: headon wall oblique guard plain mpi

Every expected value is computed here from the damped linear oscillator (not from the
code under test): t_col = pi / sqrt(k/m - (eta/2m)^2), eta = 2 sqrt(k m)|ln e|/sqrt(pi^2+ln^2 e).
"""
import math
import os
import re
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "inputs")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import check, run_check_from_command_line, run_liggghts  # noqa: E402
RADIUS, DENSITY, KN = 0.0625e-3, 1680.0, 1000.0
MASS = 4.0 / 3.0 * math.pi * RADIUS**3 * DENSITY



def collision_time(k, m_eff, e):
    ln_e = math.log(e)
    eta = 2.0 * math.sqrt(k * m_eff) * abs(ln_e) / math.sqrt(math.pi**2 + ln_e**2)
    return math.pi / math.sqrt(k / m_eff - (eta / (2.0 * m_eff)) ** 2)


def run(args, launcher, workdir, variables, infile, np_ranks=1, expect_ok=True):
    path = infile if os.path.isabs(infile) else os.path.join(INPUTS, infile)
    return run_liggghts(launcher, path, workdir, variables, np_ranks, expect_ok, timeout=600)


def crossing_times(t, gap):
    """Times where gap changes sign, linearly interpolated between steps."""
    s = np.where(np.diff(np.sign(gap)) != 0)[0]
    return [t[i] + (t[i + 1] - t[i]) * gap[i] / (gap[i] - gap[i + 1]) for i in s]


# Steps per t_col at which restitution is asserted.  Velocity Verlet samples the start
# of contact at a step boundary, an O(dt) error whose sign depends on where in a step
# contact begins: at t_col/50 it is 0.04% for e = 0.9 but 1.45% for e = 0.5 (t_col/100:
# 0.67%, t_col/200: 0.36%).  Strongly damped contacts therefore need dt <= t_col/100.
STEPS_PER_TCOL = {0.5: 100, 0.9: 50, 0.99: 50}


def headon(a):
    m_eff = MASS / 2.0
    for e in (0.5, 0.9, 0.99):
        t_col = collision_time(KN, m_eff, e)
        dt = collision_time(KN, m_eff, e) / STEPS_PER_TCOL[e]
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="headon_%g_" % e)
        run(a, a.launcher, wd, dict(e=e, mu=0.3, dt=dt, vn=0.1, vt=0, x0=7e-5, y0=0, steps=int(3 * 7e-5 / 0.1 / dt)),
            "in.binaryCollision")
        d = np.loadtxt(os.path.join(wd, "trajectory.txt"))
        t, x1, x2, vx1, vx2 = d[:, 0], d[:, 1], d[:, 2], d[:, 3], d[:, 4]
        gap = (x2 - x1) - 2 * RADIUS
        e_meas = -(vx2[-1] - vx1[-1]) / (vx2[0] - vx1[0])
        cross = crossing_times(t, gap)
        check(len(cross) == 2, "head-on e=%g: one contact" % e)
        dur = cross[1] - cross[0]
        check(abs(e_meas / e - 1) < 0.01, "head-on e=%g, dt=t_col/%d: measured restitution %.5f, error %.3f%% (< 1%%)"
              % (e, STEPS_PER_TCOL[e], e_meas, 100 * (e_meas / e - 1)))
        check(abs(dur / t_col - 1) < 0.02, "head-on e=%g: contact %.4e s vs t_col %.4e s, error %.3f%% (< 2%%)"
              % (e, dur, t_col, 100 * (dur / t_col - 1)))
        log = open(os.path.join(wd, "log.liggghts")).read()
        m = re.search(r"particle\s+1\s+1\s+\S+\s+\S+\s+(\S+)", log)
        check(m is not None and abs(float(m.group(1)) / t_col - 1) < 1e-5,
              "head-on e=%g: reported t_col matches" % e)


def wall(a):
    for e in (0.5, 0.9, 0.99):
        t_col = collision_time(KN, MASS, e)  # a wall: m_eff = m
        dt = t_col / (STEPS_PER_TCOL[e] * math.sqrt(2))  # about t_col(particle pair)/N
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="wall_%g_" % e)
        run(a, a.launcher, wd, dict(e=e, dt=dt, vn=0.1, steps=int(3 * 4e-5 / 0.1 / dt)), "in.wallCollision")
        d = np.loadtxt(os.path.join(wd, "trajectory.txt"))
        t, x1, vx1 = d[:, 0], d[:, 1], d[:, 2]
        gap = x1 - RADIUS
        e_meas = -vx1[-1] / vx1[0]
        cross = crossing_times(t, gap)
        check(len(cross) == 2, "wall e=%g: one contact" % e)
        dur = cross[1] - cross[0]
        check(abs(e_meas / e - 1) < 0.01, "wall e=%g, dt=t_col/%.0f: measured restitution %.5f, error %.3f%% (< 1%%)"
              % (e, t_col / dt, e_meas, 100 * (e_meas / e - 1)))
        check(abs(dur / t_col - 1) < 0.02, "wall e=%g: contact %.4e s vs t_col %.4e s, error %.3f%% (< 2%%)"
              % (e, dur, t_col, 100 * (dur / t_col - 1)))
        log = open(os.path.join(wd, "log.liggghts")).read()
        m = re.search(r"wall\s+1\s+2\s+\S+\s+\S+\s+(\S+)", log)
        check(m is not None and abs(float(m.group(1)) / t_col - 1) < 1e-5, "wall e=%g: reported t_col matches" % e)


def oblique(a):
    """Sliding throughout: the tangential impulse is mu times the normal impulse.

    Each sphere moves 0.01 m/s normal and 0.04 m/s tangential: the contact-point slip
    (0.08 m/s) exceeds the 7 mu (1+e) v_n = 0.04 m/s that friction and the induced
    spin can take away, so the contact slides to the end.  The spheres are offset so
    that they are aligned at mid-contact; the normal then turns by only +-0.1 mrad."""
    mu, e = 0.3, 0.9
    vn, vt, gap = 0.01, 0.04, 1e-7
    t_col = collision_time(KN, MASS / 2, e)
    dt = t_col / 50.0
    t_mid = gap / (2 * vn) + t_col / 2
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="oblique_")
    run(a, a.launcher, wd, dict(e=e, mu=mu, dt=dt, vn=vn, vt=vt, x0=RADIUS + gap / 2, y0=vt * t_mid,
                                steps=int(3 * t_mid / dt)), "in.binaryCollision")
    d = np.loadtxt(os.path.join(wd, "trajectory.txt"))
    vx1, vy1 = d[:, 3], d[:, 5]
    j_n = MASS * abs(vx1[-1] - vx1[0])
    j_t = MASS * abs(vy1[-1] - vy1[0])
    check(abs(j_n / (MASS * (1 + e) * vn) - 1) < 0.01, "oblique: normal impulse is (1+e) m v_n within 1%")
    check(abs(j_t / (mu * j_n) - 1) < 0.02, "oblique mu=%g: J_t/(mu J_n) = %.5f, error %.3f%% (< 2%%)"
          % (mu, j_t / (mu * j_n), 100 * (j_t / (mu * j_n) - 1)))


def guard(a):
    """dt above t_col/dt_fraction stops the run with a message and a non-zero exit."""
    e = 0.9
    t_col = collision_time(KN, MASS / 2, e)
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="guard_")
    base = dict(e=e, mu=0.3, vn=0.1, vt=0, x0=7e-5, y0=0, steps=10)
    p = run(a, a.launcher, wd, dict(base, dt=t_col / 45.0), "in.binaryCollision", expect_ok=False)
    check(p.returncode != 0, "guard: dt = t_col/45 exits non-zero (%d)" % p.returncode)
    check("exceeds t_col/dt_fraction" in p.stdout and "contact/lsd" in p.stdout,
          "guard: the error names fix contact/lsd and t_col/dt_fraction")
    p = run(a, a.launcher, wd, dict(base, dt=t_col / 55.0), "in.binaryCollision", expect_ok=False)
    check(p.returncode == 0, "guard: dt = t_col/55 runs")
    bad = os.path.join(wd, "in.badKeyword")
    with open(os.path.join(INPUTS, "in.binaryCollision")) as f:
        text = f.read().replace("mu ${mu}", "mu ${mu} restitution 0.9")
    with open(bad, "w") as f:
        f.write(text)
    p = run(a, a.launcher, wd, dict(base, dt=t_col / 55.0), bad, expect_ok=False)
    check(p.returncode != 0 and "unknown keyword 'restitution'" in p.stdout,
          "guard: an unknown keyword is an error that names it")


TIMING = re.compile(r"(Loop time|time \(%\)|finish time|Setting up run at|LIGGGHTS \(Version|Total wall time)")


def comparable(text):
    return [l for l in text.splitlines() if not TIMING.search(l)]


def plain(a):
    """liggghtsBFB runs a plain LIGGGHTS input exactly as Debian's liggghts."""
    for ranks in (1, 2):
        outs = []
        for exe in (a.liggghts, a.launcher):
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="plain_%d_" % ranks)
            p = run(a, exe, wd, {}, "in.plain", np_ranks=ranks)
            outs.append((comparable(p.stdout), comparable(open(os.path.join(wd, "log.liggghts")).read())))
        check(outs[0][0] == outs[1][0], "plain, %d rank(s): screen output identical but for timings" % ranks)
        check(outs[0][1] == outs[1][1], "plain, %d rank(s): log file identical but for timings" % ranks)


def mpi(a):
    """The LSD collision gives the same result on 2 ranks (the pair straddles them)."""
    e = 0.9
    dt = collision_time(KN, MASS / 2, e) / 50.0
    res = []
    for ranks in (1, 2):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="mpi_%d_" % ranks)
        run(a, a.launcher, wd, dict(e=e, mu=0.3, dt=dt, vn=0.1, vt=0.05, x0=7e-5, y0=0, steps=int(3 * 7e-5 / 0.1 / dt)),
            "in.binaryCollision", np_ranks=ranks)
        res.append(np.loadtxt(os.path.join(wd, "trajectory.txt"))[-1])
    diff = np.max(np.abs(res[0] - res[1]) / np.maximum(np.abs(res[0]), 1e-30))
    check(diff < 1e-10, "mpi: 2-rank final state equals serial, max relative difference %.2e" % diff)


def main():
    run_check_from_command_line({"headon": headon, "wall": wall, "oblique": oblique, "guard": guard, "plain": plain, "mpi": mpi}, "bfb_collisions_")


if __name__ == "__main__":
    main()
