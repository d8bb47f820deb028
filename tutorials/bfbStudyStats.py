"""The statistics of one case of the parametric study: its time series read from the case's
postProcessing, the averaging window, and each quantity's mean, std, 95% interval, n and
n_eff (bfbTimeAverage.window_statistics).

Series and where they come from:
- every sampleEvery CFD steps (the function objects of system/controlDict): the outlet's flux-weighted
  mass fractions Y_* (postProcessing/outletComposition), and from them the mole fractions
  X_*; the bed height of bedStatistics (postProcessing/bed);
- every written time (bfbBubbles, postProcessing/bubbles/bubbles_summary.csv, after the
  segments a committed state carried, postProcessing/bubbleSegments/): H_bed and
  dH (Eq. 31, the 'top' rule of the tutorials), N_b, V_b (Eq. 32), d_b, the phase shares,
  B/E and T_diff; and (bubbles.h5, each time's particles.h5) the particles' number-averaged
  Re_p and Nu_p per phase and over the bed, and their mean convective heat-transfer rate.
A case that was resumed has one folder per start time under each function object's
folder; a later start replaces the earlier run's samples from its start on.

The window: an explicit (t0, t1), or by default from the latest MSER start of the outlet
CH4 and the bed height (bfbTimeAverage.latest_steady_state_start, batches of tau_int) to
the end of the run; a series shorter than 40 of its correlation times (the outlet CH4 of a
run of a few seconds) gets shorter batches, and the window rule says so; a drifting one
refuses the window."""
import csv
import glob
import json
import math
import os
import subprocess

import numpy as np

from bfbTimeAverage import MIN_EFFECTIVE_SAMPLES, latest_steady_state_start, window_statistics

SPECIES = ("CO", "H2", "CH4", "H2O", "CO2", "Ar")
# study.json's names of bfbBubbles' per-time columns
BUBBLE_COLUMNS = {"H_bed_m": "H_bed", "dH_m": "dH", "N_b": "N_b", "V_b_m3": "V_b", "d_b_m": "d_b_mean",
                  "frac_BP": "frac_BP", "frac_IP": "frac_IP", "frac_EP": "frac_EP", "BE_ratio": "BE_ratio",
                  "T_diff_K": "T_diff"}
PHASES = ("BP", "IP", "EP")
# Names of the schema that no series of the case holds yet
NOT_YET = ()


class StudyDataError(ValueError):
    """A case's postProcessing lacks a series, or a window cannot be averaged."""


def molar_masses():
    """kg/mol of SPECIES, libbfbchem's (bfbChem transport of each pure species)."""
    out = {}
    for s in SPECIES:
        p = subprocess.run(["bfbChem", "transport", "-T", "673", "-p", "101325", "-X", s + "=1", "--json"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        if p.returncode != 0:
            raise StudyDataError("bfbChem transport -X %s=1 failed: %s" % (s, p.stderr.strip()))
        out[s] = json.loads(p.stdout)["M_kg_mol"]
    return out


def _function_object_series(case, name, filename):
    """(header columns, rows as an array) of postProcessing/<name>/<start>/<filename>, the
    start folders joined in time order, each later start replacing the samples from it on."""
    folders = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", filename)),
                     key=lambda f: float(os.path.basename(os.path.dirname(f))))
    if not folders:
        raise StudyDataError("%s: no postProcessing/%s/*/%s (the case's function object %s)"
                             % (case, name, filename, name))
    header, joined = None, None
    for f in folders:
        start = float(os.path.basename(os.path.dirname(f)))
        columns = None
        for line in open(f):
            if line.startswith("#"):
                columns = line[1:].split()
            else:
                break
        rows = np.atleast_2d(np.loadtxt(f, comments="#"))
        if rows.size == 0:
            continue
        header = header or columns
        # the state at the start time is the earlier run's (the resumed one writes from the
        # step after it)
        joined = rows if joined is None else np.vstack([joined[joined[:, 0] <= start + 1e-12], rows])
    if joined is None:
        raise StudyDataError("%s: postProcessing/%s holds no samples" % (case, name))
    return header, joined


def outlet_series(case, masses):
    """{name: (t, values)}: Y_<species> and X_<species> at the outlet, every CFD step."""
    header, rows = _function_object_series(case, "outletComposition", "surfaceFieldValue.dat")
    t = rows[:, 0]
    y = {}
    for s in SPECIES:
        key = "weightedAverage(%s)" % s.upper() if s == "Ar" else "weightedAverage(%s)" % s
        names = [h.lower() for h in header]
        if key.lower() not in names:
            raise StudyDataError("%s: postProcessing/outletComposition has no column %s (columns: %s)"
                                 % (case, key, " ".join(header)))
        y[s] = rows[:, names.index(key.lower())]
    moles = {s: y[s] / masses[s] for s in SPECIES}
    total = sum(moles.values())
    out = {}
    for s in SPECIES:
        out["Y_" + s] = (t, y[s])
        out["X_" + s] = (t, moles[s] / total)
    return out


def bed_height_series(case):
    """(t, H_bed) of bedStatistics (the column bedHeight, by the case's surface rule)."""
    header, rows = _function_object_series(case, "bed", "bedStatistics.dat")
    if "bedHeight" not in header:
        raise StudyDataError("%s: postProcessing/bed/*/bedStatistics.dat has no column bedHeight (columns: %s)"
                             % (case, " ".join(header)))
    return rows[:, 0], rows[:, header.index("bedHeight")]


SEGMENTS = "bubbleSegments"


def bubble_analyses(case):
    """[(first time s, folder)] of the case's bfbBubbles analyses in time order: the segments a
    committed state carried (postProcessing/bubbleSegments/<first time>/, each the analysis of
    the written times before the state was saved, whose time folders the state left out),
    then the current one (postProcessing/bubbles).  Each is used up to the next one's first
    time, as the function objects' start folders are."""
    out = []
    for folder in glob.glob(os.path.join(case, "postProcessing", SEGMENTS, "*")):
        try:
            out.append((float(os.path.basename(folder)), folder))
        except ValueError:
            pass
    out.sort()
    current = os.path.join(case, "postProcessing", "bubbles")
    if os.path.isfile(os.path.join(current, "bubbles_summary.csv")):
        out.append((_first_summary_time(current), current))
    if not out:
        raise StudyDataError("%s: no postProcessing/bubbles/bubbles_summary.csv (bfbBubbles, the Allrun's "
                             "post-processing)" % case)
    return out


def _first_summary_time(folder):
    with open(os.path.join(folder, "bubbles_summary.csv")) as f:
        rows = csv.DictReader(f)
        first = next(rows, None)
    return float(first["time"]) if first else math.inf


def _join_analyses(case, read):
    """{name: (t, values)} of read(folder) -> {name: (t, values)} over the case's analyses,
    each up to the next one's first time."""
    analyses = bubble_analyses(case)
    joined = {}
    for i, (_, folder) in enumerate(analyses):
        until = analyses[i + 1][0] if i + 1 < len(analyses) else math.inf
        for name, (t, v) in read(folder).items():
            keep = t < until - 1e-12
            if name in joined:
                t0, v0 = joined[name]
                joined[name] = (np.concatenate([t0, t[keep]]), np.concatenate([v0, v[keep]]))
            else:
                joined[name] = (t[keep], v[keep])
    return joined


def bubble_series(case):
    """{study name: (t, values)} of bfbBubbles' per-time summary."""
    def read(folder):
        path = os.path.join(folder, "bubbles_summary.csv")
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise StudyDataError("%s: bubbles_summary.csv holds no time" % path)
        t = np.array([float(r["time"]) for r in rows])
        return {name: (t, np.array([float(r[col]) for r in rows])) for name, col in BUBBLE_COLUMNS.items()}
    return _join_analyses(case, read)


PARTICLE_HEAT = "q_particle.csv"


def particle_heat_rates(case, times):
    """The number mean of the particles' gas-particle convective heat-transfer rate q_gp (W)
    at each of times (s), from the particles.h5 of each written time; NaN where a time has
    none."""
    import h5py
    q = []
    for time_name in ("%.12g" % x for x in times):
        h5 = os.path.join(case, time_name, "particles.h5")
        if not os.path.isfile(h5):
            q.append(np.nan)
            continue
        with h5py.File(h5, "r") as f:
            q.append(float(np.mean(f["q_gp"])) if "q_gp" in f else np.nan)
    return np.array(q)


def particle_series(case):
    """{study name: (t, values)} of the particles at every written time: the number-averaged
    Re_p and Nu_p of each phase (bfbBubbles, bubbles.h5 'particles'), of the bed's particles
    (the three phases' averages weighted by their numbers), and q_particle_W, the number
    mean of the particles' gas-particle convective heat-transfer rate q_gp (W; the
    particles.h5 of each written time, or a carried segment's q_particle.csv)."""
    import h5py

    def read(folder):
        path = os.path.join(folder, "bubbles.h5")
        if not os.path.isfile(path):
            raise StudyDataError("%s: no bubbles.h5 (bfbBubbles)" % folder)
        out = {}
        with h5py.File(path, "r") as f:
            g = f["particles"]
            t = np.asarray(g["time"], dtype=float)
            counts = {k: np.asarray(g["n_" + k], dtype=float) for k in PHASES}
            for quantity in ("Re", "Nu"):
                values = {k: np.asarray(g["%s_p_%s" % (quantity, k)], dtype=float) for k in PHASES}
                for k in PHASES:
                    out["%s_%s" % (quantity, k)] = (t, values[k])
                weighted = sum(np.where(counts[k] > 0, counts[k] * values[k], 0.0) for k in PHASES)
                total = sum(counts.values())
                with np.errstate(invalid="ignore", divide="ignore"):
                    out[quantity + "_mean"] = (t, np.where(total > 0, weighted / total, np.nan))
        carried = os.path.join(folder, PARTICLE_HEAT)
        if os.path.isfile(carried):
            with open(carried) as f:
                by_time = {"%.12g" % float(r["time"]): float(r["q_gp_mean_W"]) for r in csv.DictReader(f)}
            q = np.array([by_time.get("%.12g" % x, np.nan) for x in t])
        else:
            q = particle_heat_rates(case, t)
        out["q_particle_W"] = (t, q)
        return out
    return _join_analyses(case, read)


def window(case, masses, average=None):
    """The averaging window (t0, t1) and how it was chosen: the explicit one, or the latest
    MSER start of the outlet CH4 and the bed height to the end of the run."""
    outlet = outlet_series(case, masses)
    t_end = float(outlet["Y_CH4"][0][-1])
    if average is not None:
        t0, t1 = average
        if t1 > t_end + 1e-12:
            raise StudyDataError("%s: the window -average %g:%g ends after the run (t = %g s)"
                                 % (case, t0, t1, t_end))
        return (t0, t1), "explicit (-average)"
    t_bed, h_bed = bed_height_series(case)
    notes = []
    t0, which, starts = latest_steady_state_start({"outlet Y_CH4": outlet["Y_CH4"], "bed height": (t_bed, h_bed)},
                                                  notes)
    return (t0, t_end), "MSER start of %s (%s)%s" % (
        which, ", ".join("%s %.4g s" % (q, s) for q, s in sorted(starts.items())),
        "; " + "; ".join(notes) if notes else "")


def window_statistics_of(t, values, span, name, skip_undefined=False):
    """The study's statistics of one series over span = (t0, t1): dict(mean, std, ci95, n,
    n_eff[, n_undefined][, reason]).  skip_undefined: non-finite samples (a mean bubble volume
    at a time without bubbles) are left out and counted, instead of refused."""
    t0, t1 = span
    inside = (t >= t0 - 1e-12) & (t <= t1 + 1e-12)
    undefined = int(np.sum(inside & ~np.isfinite(values))) if skip_undefined else 0
    if undefined:
        inside &= np.isfinite(values)
    if inside.sum() < 2:
        return dict(mean=None, std=None, ci95=None, n=int(inside.sum()), n_eff=None,
                    reason="%s: fewer than 2 samples in the window %g-%g s" % (name, t0, t1))
    r = window_statistics(values[inside], name)
    out = dict(mean=r["mean"], std=r["std"], ci95=r["ci95"], n=r["n"], n_eff=r["n_eff"])
    if undefined:
        out["n_undefined"] = undefined
    if r["reason"]:
        out["reason"] = r["reason"]
    return out


def case_statistics(case, masses, average=None):
    """dict(window_s, window_rule, stats {name: dict(mean, std, ci95, n, n_eff)}, not_available)."""
    span, rule = window(case, masses, average)
    per_time = bubble_series(case)
    per_time.update(particle_series(case))
    series = dict(outlet_series(case, masses))
    series.update(per_time)
    # the per-time quantities of a time without bubbles (or particles of a phase) are
    # undefined there: they average over the times that have them
    stats = {name: window_statistics_of(t, v, span, name, skip_undefined=name in per_time)
             for name, (t, v) in sorted(series.items())}
    return dict(window_s=list(span), window_rule=rule, stats=stats, not_available=list(NOT_YET))


def figure_series(case, masses, every_s=1e-3):
    """What the figures across cases need of a case, small enough to keep without the case:
    the outlet mole fractions against time (one sample per every_s) and the d_b profile
    against height with its correlations (bfbBubbles; a case resumed from a saved state
    has the profile of its last analysis only, the written times since the state: the
    segments' height bins differ, so they are not merged)."""
    import h5py
    outlet = outlet_series(case, masses)
    t = outlet["X_CH4"][0]
    keep = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + every_s / 2, every_s)).clip(0, len(t) - 1))
    out = dict(outlet_t_s=t[keep].tolist(), outlet_X={s: outlet["X_" + s][1][keep].tolist() for s in SPECIES})
    path = os.path.join(case, "postProcessing", "bubbles", "bubbles.h5")
    with h5py.File(path, "r") as f:
        g = f["profiles"]
        out["profile"] = {k: [finite_or_none(x) for x in np.asarray(g[k], dtype=float)]
                          for k in ("h", "d_b_mean", "d_b_HorioNonaka", "d_b_Darton")}
    return out


def check_window_samples(average, write_interval, step):
    """A named error before anything runs when a window cannot hold MIN_EFFECTIVE_SAMPLES of
    the per-write quantities (write_interval) or of the per-step ones (step), all s."""
    t0, t1 = average
    per_write = (t1 - t0) / write_interval
    if per_write < MIN_EFFECTIVE_SAMPLES:
        raise StudyDataError("-average %g:%g holds %.1f written times at -writeInterval %g s: fewer than the %d "
                             "effective samples a 95%% interval needs (the bubble and phase statistics are per "
                             "written time); lengthen the window or write more often"
                             % (t0, t1, per_write, write_interval, MIN_EFFECTIVE_SAMPLES))
    per_step = (t1 - t0) / step
    if per_step < MIN_EFFECTIVE_SAMPLES:
        raise StudyDataError("-average %g:%g holds %.1f CFD steps of %g s: fewer than %d samples"
                             % (t0, t1, per_step, step, MIN_EFFECTIVE_SAMPLES))


def finite_or_none(x):
    """JSON-safe number: None for None, NaN or inf."""
    return None if x is None or not math.isfinite(x) else float(x)
