#!/usr/bin/python3
"""Integration tests of fix contact/lsd and the liggghtsBFB launcher: real LIGGGHTS runs.

usage: collisions.py <check> --launcher PATH [--liggghts PATH] [--workdir DIR]
checks: headon wall oblique guard plain mpi equivalent history integrate

headon, oblique and mpi run each case with both contact styles under fix contact/lsd:
LIGGGHTS's 'pair_style gran model hooke/stiffness' (contact=hooke) and our 'pair_style
gran/lsd' (contact=lsd); equivalent compares the two trajectories step by step.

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
    variables = dict(variables)
    if "contact" in variables:  # the inputs' switch: lsd 1 selects pair_style gran/lsd
        variables["lsd"] = int(variables.pop("contact") == "lsd")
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
CONTACTS = ("hooke", "lsd")


def headon(a):
    for contact in CONTACTS:
        headon_with(a, contact)


def headon_with(a, contact):
    m_eff = MASS / 2.0
    for e in (0.5, 0.9, 0.99):
        t_col = collision_time(KN, m_eff, e)
        dt = collision_time(KN, m_eff, e) / STEPS_PER_TCOL[e]
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="headon_%s_%g_" % (contact, e))
        run(a, a.launcher, wd, dict(e=e, mu=0.3, dt=dt, vn=0.1, vt=0, x0=7e-5, y0=0, steps=int(3 * 7e-5 / 0.1 / dt),
                                    contact=contact),
            "in.binaryCollision")
        d = np.loadtxt(os.path.join(wd, "trajectory.txt"))
        t, x1, x2, vx1, vx2 = d[:, 0], d[:, 1], d[:, 2], d[:, 3], d[:, 4]
        gap = (x2 - x1) - 2 * RADIUS
        e_meas = -(vx2[-1] - vx1[-1]) / (vx2[0] - vx1[0])
        cross = crossing_times(t, gap)
        check(len(cross) == 2, "head-on %s e=%g: one contact" % (contact, e))
        dur = cross[1] - cross[0]
        check(abs(e_meas / e - 1) < 0.01, "head-on %s e=%g, dt=t_col/%d: measured restitution %.5f, error %.3f%% (< 1%%)"
              % (contact, e, STEPS_PER_TCOL[e], e_meas, 100 * (e_meas / e - 1)))
        check(abs(dur / t_col - 1) < 0.02, "head-on %s e=%g: contact %.4e s vs t_col %.4e s, error %.3f%% (< 2%%)"
              % (contact, e, dur, t_col, 100 * (dur / t_col - 1)))
        log = open(os.path.join(wd, "log.liggghts")).read()
        m = re.search(r"particle\s+1\s+1\s+\S+\s+\S+\s+(\S+)", log)
        check(m is not None and abs(float(m.group(1)) / t_col - 1) < 1e-5,
              "head-on %s e=%g: reported t_col matches" % (contact, e))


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
    for contact in CONTACTS:
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="oblique_%s_" % contact)
        run(a, a.launcher, wd, dict(e=e, mu=mu, dt=dt, vn=vn, vt=vt, x0=RADIUS + gap / 2, y0=vt * t_mid,
                                    steps=int(3 * t_mid / dt), contact=contact), "in.binaryCollision")
        d = np.loadtxt(os.path.join(wd, "trajectory.txt"))
        vx1, vy1 = d[:, 3], d[:, 5]
        j_n = MASS * abs(vx1[-1] - vx1[0])
        j_t = MASS * abs(vy1[-1] - vy1[0])
        check(abs(j_n / (MASS * (1 + e) * vn) - 1) < 0.01, "oblique %s: normal impulse is (1+e) m v_n within 1%%" % contact)
        check(abs(j_t / (mu * j_n) - 1) < 0.02, "oblique %s mu=%g: J_t/(mu J_n) = %.5f, error %.3f%% (< 2%%)"
              % (contact, mu, j_t / (mu * j_n), 100 * (j_t / (mu * j_n) - 1)))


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
    for contact in CONTACTS:
        res = []
        for ranks in (1, 2):
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="mpi_%s_%d_" % (contact, ranks))
            run(a, a.launcher, wd, dict(e=e, mu=0.3, dt=dt, vn=0.1, vt=0.05, x0=7e-5, y0=0,
                                        steps=int(3 * 7e-5 / 0.1 / dt), contact=contact),
                "in.binaryCollision", np_ranks=ranks)
            res.append(np.loadtxt(os.path.join(wd, "trajectory.txt"))[-1])
        diff = np.max(np.abs(res[0] - res[1]) / np.maximum(np.abs(res[0]), 1e-30))
        check(diff < 1e-10, "mpi %s: 2-rank final state equals serial, max relative difference %.2e" % (contact, diff))


def equivalent(a):
    """pair_style gran/lsd against hooke/stiffness, same fix contact/lsd: every step of
    head-on, sticking and sliding oblique collisions, serial and on 2 ranks (the pair
    straddling them), to 1e-12 of each column's largest magnitude.  The contact durations
    are the times where the gap changes sign, which then agree as well.  Then a dense bed
    (in.denseBed), whole states compared."""
    cases = []
    for e in (0.5, 0.9, 0.99):
        dt = collision_time(KN, MASS / 2, e) / STEPS_PER_TCOL[e]
        cases.append(("head-on e=%g" % e, dict(e=e, mu=0.3, dt=dt, vn=0.1, vt=0, x0=7e-5, y0=0,
                                                steps=int(3 * 7e-5 / 0.1 / dt)), 1))
    e = 0.9
    dt = collision_time(KN, MASS / 2, e) / 50.0
    for label, vt, y0, mu in (("sticking", 0.002, 2e-5, 0.3), ("sliding", 0.05, 0.0, 0.3),
                              ("sliding mu=0.1", 0.04, 3e-5, 0.1), ("frictionless", 0.05, 1e-5, 0.0)):
        cases.append(("oblique " + label, dict(e=e, mu=mu, dt=dt, vn=0.1, vt=vt, x0=7e-5, y0=y0,
                                               steps=int(3 * 7e-5 / 0.1 / dt)), 1))
    cases.append(("oblique sliding, 2 ranks", dict(cases[-2][1]), 2))
    dense = dict(steps=3000, lsdArgs="history_reset neighbor")
    for label, variables, ranks in cases:
        runs = []
        for contact in CONTACTS:
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="equivalent_%s_" % contact)
            run(a, a.launcher, wd, dict(variables, contact=contact), "in.binaryCollision", np_ranks=ranks)
            runs.append(np.loadtxt(os.path.join(wd, "trajectory.txt")))
        hooke, lsd = runs
        scale = np.maximum(np.max(np.abs(hooke), axis=0), 1e-300)
        diff = np.max(np.abs(lsd - hooke) / scale) if hooke.shape == lsd.shape else float("inf")
        dur = [np.diff(crossing_times(r[:, 0], (r[:, 2] - r[:, 1]) - 2 * RADIUS)) for r in runs]
        ddur = abs(dur[0][0] - dur[1][0]) / dur[0][0] if len(dur[0]) and len(dur[1]) else float("inf")
        check(diff <= 1e-12 and ddur <= 1e-12,
              "equivalent, %s: %d steps, max difference %.1e of each column's range, contact duration %.1e"
              % (label, len(hooke), diff, ddur))
    # A dense, rattling bed (306 spheres, 12 contacts each, contacts opening and closing):
    # with LIGGGHTS's rule for the history of a pair that parts (kept until re-neighbouring)
    # every particle's state is identical to hooke/stiffness's to the last bit; with ours
    # (history_reset contact, the default) the runs part where a contact reopens.
    for label, variables, ranks in (("dense bed", dense, 1), ("dense bed, re-neighbouring every step",
                                                                dict(dense, check="no"), 1),
                                    ("dense bed, 2 ranks, re-neighbouring every step", dict(dense, check="no"), 2),
                                    ("dense bed, history_reset contact", dict(dense, lsdArgs="history_reset contact"),
                                     1)):
        states = []
        for contact in CONTACTS:
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="dense_%s_" % contact)
            run(a, a.launcher, wd, dict(variables, contact=contact), "in.denseBed", np_ranks=ranks)
            states.append(np.loadtxt(os.path.join(wd, "bed.dump"), skiprows=9))
        moving = np.max(np.abs(states[0][:, 4:7]))
        differing = int(np.sum(np.max(np.abs(states[0] - states[1]), axis=1) > 0))
        worst = np.max(np.abs(states[0][:, 4:7] - states[1][:, 4:7])) / moving
        if variables["lsdArgs"] == "history_reset neighbor":
            check(differing == 0 and moving > 1e-5, "equivalent, %s: %d particles, %d steps, speeds up to %.1e m/s: "
                  "%d particles differ" % (label, len(states[0]), variables["steps"], moving, differing))
        else:
            check(np.all(np.isfinite(states[1])), "%s: %d of %d particles differ from hooke/stiffness, velocities "
                  "by up to %.1e of the largest (contacts that reopen start without a spring)"
                  % (label, differing, len(states[0]), worst))


def history(a):
    """The tangential history of gran/lsd survives re-neighbouring, migration to another
    rank and a restart file, all in the middle of a contact whose outcome depends on it
    (in.historyTransport: the pair crosses the ranks' boundary at mid-contact, where the
    restart file is written).  Each variant must reproduce the serial run's trajectory
    to 1e-12 of each column's range; without friction (no history) the result differs."""
    e = 0.9
    t_col = collision_time(KN, MASS / 2, e)
    dt = t_col / 50.0
    t_contact = (2 * 6.26e-5 - 2 * RADIUS) / 0.02
    steps1 = int((t_contact + t_col / 2) / dt)
    steps2 = int(1.5 * t_col / dt) + 50
    base = dict(dt=dt, steps1=steps1, steps2=steps2, check="yes", mu=0.3, lsd=1, inputs=INPUTS)

    def trajectory(label, variables, infile="in.historyTransport", ranks=1, restart=None):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="history_%s_" % label.replace(" ", "_").replace(",", ""))
        v = dict(base, **variables)
        v["restartfile"] = restart or os.path.join(wd, "restart.mid")
        v["trajectory"] = os.path.join(wd, "trajectory.txt")
        run(a, a.launcher, wd, v, infile, np_ranks=ranks)
        return np.loadtxt(v["trajectory"]), v["restartfile"]

    reference, restart_file = trajectory("serial", {})
    x = reference[:, 1]
    check(x[0] < 0 < x[-1], "history: the pair drifts across x = 0 (from %.2e to %.2e m)" % (x[0], x[-1]))
    gap = np.hypot(reference[:, 5] - reference[:, 2], reference[:, 6] - reference[:, 3]) - 2 * RADIUS
    touching = np.where(gap < 0)[0]
    check(len(touching) and touching[0] < steps1 < touching[-1] and x[touching[0]] < 0 < x[touching[-1]],
          "history: the contact (steps %d-%d) spans the restart step %d and the crossing"
          % (touching[0] if len(touching) else -1, touching[-1] if len(touching) else -1, steps1))
    variants = [("re-neighbouring every step", trajectory("reneighbour", dict(check="no"))[0]),
                ("2 ranks, migrating at mid-contact", trajectory("mpi", dict(check="no"), ranks=2)[0]),
                ("restart at mid-contact", trajectory("restart", {}, "in.historyTransportRestart",
                                                       restart=restart_file)[0]),
                ("restart at mid-contact read on 2 ranks", trajectory("restart mpi", dict(check="no"),
                                                                       "in.historyTransportRestart", ranks=2,
                                                                       restart=restart_file)[0])]
    scale = np.maximum(np.max(np.abs(reference), axis=0), 1e-300)
    for label, t in variants:
        ref = reference[-len(t):]
        # LIGGGHTS 3.8 restarts 'time' from 0 after read_restart: compare the steps' times
        same_times = t.shape == ref.shape and np.max(np.abs((t[:, 0] - t[0, 0]) - (ref[:, 0] - ref[0, 0]))) <= 1e-12 * scale[0]
        diff = np.max(np.abs(t[:, 1:] - ref[:, 1:]) / scale[1:]) if same_times else float("inf")
        check(diff <= 1e-12, "history, %s: %d steps, max difference %.1e of each column's range" % (label, len(t), diff))
    frictionless = trajectory("frictionless", dict(mu=0.0))[0]
    dvz = abs(frictionless[-1, 9] - reference[-1, 9]) / abs(reference[0, 9])
    check(dvz > 1e-2, "history: the tangential spring matters (without friction vz1 ends %.1f%% apart)" % (100 * dvz))


def integrate(a):
    """The weight given by fix nve/sphere/bfb or fix bfb/exchange ('gravity') against
    LIGGGHTS's fix gravity, on the dense, rattling bed (gravity off the axes, so that its
    unit vector is rounded): every particle's final state identical to the last bit.
    nve/sphere/bfb against nve/sphere (with its own gravity and with fix gravity), serial,
    on 2 ranks re-neighbouring every step, gran/lsd and hooke/stiffness; bfb/exchange in a
    uniform gas (drag, pressure force) with its gravity against fix gravity, its exact
    integrator and its explicit one (over nve/sphere)."""
    cases = (("gran/lsd", dict(steps=3000, contact="lsd"), 1, (("nve", 0), ("bfb", 1), ("bfbForce", 2))),
             ("gran/lsd, 2 ranks, re-neighbouring every step", dict(steps=3000, contact="lsd", check="no"), 2,
              (("nve", 0), ("bfb", 1), ("bfbForce", 2))),
             ("hooke/stiffness", dict(steps=1500, contact="hooke"), 1, (("nve", 0), ("bfb", 1), ("bfbForce", 2))),
             ("bfb/exchange exact, gran/lsd", dict(steps=3000, contact="lsd"), 1, (("fix gravity", 3), ("bfb", 4))),
             ("bfb/exchange exact, 2 ranks", dict(steps=3000, contact="lsd", check="no"), 2,
              (("fix gravity", 3), ("bfb", 4))),
             ("bfb/exchange explicit", dict(steps=3000, contact="lsd"), 1, (("fix gravity", 5), ("bfb", 6))))
    labels = {"bfb": "its own gravity", "bfbForce": "fix gravity"}
    for label, variables, ranks, variants in cases:
        states = {}
        for integrator, number in variants:
            wd = tempfile.mkdtemp(dir=a.workdir, prefix="integrate_%d_" % number)
            run(a, a.launcher, wd, dict(variables, integrator=number), "in.denseBed", np_ranks=ranks)
            states[integrator] = np.loadtxt(os.path.join(wd, "bed.dump"), skiprows=9)
        reference = states[variants[0][0]]
        moving = np.max(np.abs(reference[:, 4:7]))
        for integrator, _ in variants[1:]:
            differing = int(np.sum(np.any(states[integrator] != reference, axis=1)))
            check(differing == 0 and moving > 1e-5 and reference.shape[0] == 306,
                  "integrate, %s: %s, %d particles, %d steps, speeds up to %.1e m/s: %d particles differ from "
                  "fix gravity's" % (label, labels.get(integrator, "its gravity"), len(reference),
                                     variables["steps"], moving, differing))


def main():
    run_check_from_command_line({"headon": headon, "wall": wall, "oblique": oblique, "guard": guard, "plain": plain, "mpi": mpi,
                                 "equivalent": equivalent, "history": history,
                                 "integrate": integrate}, "bfb_collisions_")


if __name__ == "__main__":
    main()
