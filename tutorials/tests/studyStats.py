#!/usr/bin/python3
"""bfbStudyStats on a constructed case folder (no run): the outlet series of a resumed run
(two start folders; the later one replaces the earlier run's samples from its start on),
mole fractions from mass fractions (sum 1, the ratio of two species = the ratio of their
Y/M), a window's statistics of a known series, the bubble quantities of times without
bubbles left out (counted), the bubble analyses a saved state carried (segments, each up
to the next one's first time) joined with the current one, and named errors for a
missing function object or column."""
import os
import shutil
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(HERE, ".."))
from bfbtest import check, finish  # noqa: E402
import bfbStudyStats as S  # noqa: E402

MASSES = {"CO": 0.02801, "H2": 0.002016, "CH4": 0.016043, "H2O": 0.018015, "CO2": 0.044009, "Ar": 0.039948}
COLUMNS = "Time weightedAverage(CO) weightedAverage(H2) weightedAverage(CH4) weightedAverage(H2O) " \
          "weightedAverage(CO2) weightedAverage(AR) weightedAverage(T)"


def write_outlet(case, start, t, y_ch4):
    folder = os.path.join(case, "postProcessing", "outletComposition", start)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "surfaceFieldValue.dat"), "w") as f:
        f.write("# Region type : patch outlet\n# %s\n" % COLUMNS)
        for ti, y in zip(t, y_ch4):
            rest = (1 - y) / 5
            f.write("%.10g %.10g %.10g %.10g %.10g %.10g %.10g 673\n" % (ti, rest, rest, y, rest, rest, rest))


def write_bubbles(case, t, n_b, v_b, folder=None):
    folder = folder or os.path.join(case, "postProcessing", "bubbles")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "bubbles_summary.csv"), "w") as f:
        cols = ["time"] + sorted(set(S.BUBBLE_COLUMNS.values()))
        f.write(",".join(cols) + "\n")
        for ti, n, v in zip(t, n_b, v_b):
            row = {c: 0.5 for c in cols}
            row.update(time=ti, N_b=n, V_b=v)
            f.write(",".join("%.10g" % row[c] if not (isinstance(row[c], float) and np.isnan(row[c])) else "nan"
                             for c in cols) + "\n")


def main():
    work = tempfile.mkdtemp(prefix="bfb_studyStats_")
    case = os.path.join(work, "case1")
    rng = np.random.default_rng(7)
    # the first run to 0.5 s, killed; the resumed one from 0.3 s on with other values
    t1 = np.round(np.arange(1, 501) * 1e-3, 6)
    write_outlet(case, "0", t1, np.full(500, 0.1))
    t2 = np.round(np.arange(301, 1001) * 1e-3, 6)
    y2 = 0.2 + 0.01 * rng.standard_normal(len(t2))
    write_outlet(case, "0.3", t2, y2)
    out = S.outlet_series(case, MASSES)
    t, y = out["Y_CH4"]
    check(len(t) == 1000 and np.all(np.diff(t) > 0) and np.all(y[t <= 0.3 + 1e-9] == 0.1)
          and np.allclose(y[t > 0.3 + 1e-9], y2),
          "a resumed run's outlet: the earlier samples to its start (0.3 s), then the resumed run's (%d samples)"
          % len(t))
    x = np.array([out["X_" + s][1] for s in S.SPECIES])
    ratio = out["X_CH4"][1] / out["X_CO"][1]
    expect = (out["Y_CH4"][1] / MASSES["CH4"]) / (out["Y_CO"][1] / MASSES["CO"])
    check(np.allclose(x.sum(axis=0), 1, rtol=1e-12) and np.allclose(ratio, expect, rtol=1e-12),
          "mole fractions from mass fractions: sum 1, X_CH4/X_CO = (Y_CH4/M_CH4)/(Y_CO/M_CO)")

    tb = np.round(np.arange(1, 201) * 5e-3, 6)
    n_b = rng.integers(0, 3, len(tb)).astype(float)
    v_b = np.where(n_b > 0, 1e-9 * (1 + 0.1 * rng.standard_normal(len(tb))), np.nan)
    write_bubbles(case, tb, n_b, v_b)
    series = S.bubble_series(case)
    check(np.array_equal(series["N_b"][1], n_b), "bubbles_summary.csv read per written time (%d times)" % len(tb))

    # a case resumed twice from saved states: segments from 0.005 s (to 0.4 s) and from
    # 0.3 s (to 0.7 s), the current analysis from 0.6 s on: each up to the next one's start
    segments = os.path.join(case, "postProcessing", S.SEGMENTS)
    parts = [(0.005, 0.4, 1.0), (0.3, 0.7, 2.0), (0.6, 1.0, 3.0)]
    for i, (t_first, t_last, n) in enumerate(parts):
        ts = tb[(tb >= t_first - 1e-12) & (tb <= t_last + 1e-12)]
        folder = os.path.join(segments, "%.12g" % t_first) if i < 2 else None
        write_bubbles(case, ts, np.full(len(ts), n), np.full(len(ts), 1e-9), folder)
    joined = S.bubble_series(case)
    tj, nj = joined["N_b"]
    expect = np.where(tb < 0.3 - 1e-12, 1.0, np.where(tb < 0.6 - 1e-12, 2.0, 3.0))
    check(np.array_equal(tj, tb) and np.array_equal(nj, expect),
          "two saved segments and the current analysis joined: each written time once (%d), each "
          "analysis up to the next one's first time" % len(tj))
    shutil.rmtree(segments)
    write_bubbles(case, tb, n_b, v_b)

    # case_statistics needs the particle series too: without bubbles.h5 it names the file
    try:
        S.case_statistics(case, MASSES, (0.5, 1.0))
        check(False, "a case without bubbles.h5 is refused")
    except S.StudyDataError as e:
        check("bubbles.h5" in str(e), "a case without bubbles.h5 is refused: %s" % e)

    # the window statistics the study reports, on the outlet CH4 of the resumed run
    stats_y = S.window_statistics_of(t, y, (0.5, 1.0), "Y_CH4")
    inside = (t >= 0.5 - 1e-12) & (t <= 1.0 + 1e-12)
    check(stats_y["n"] == inside.sum() and abs(stats_y["mean"] - np.mean(y[inside])) < 1e-15
          and stats_y["ci95"] is not None and abs(stats_y["mean"] - 0.2) < stats_y["ci95"] * 3,
          "Y_CH4 over 0.5-1 s: mean %.5f +- %.2g (%d samples, n_eff %.0f; true 0.2)"
          % (stats_y["mean"], stats_y["ci95"] or 0, stats_y["n"], stats_y["n_eff"]))
    stats_v = S.window_statistics_of(tb, v_b, (0, 1.0), "V_b_m3", skip_undefined=True)
    check(stats_v["n"] == int(np.sum(n_b > 0)) and stats_v["n_undefined"] == int(np.sum(n_b == 0)),
          "V_b over the times with bubbles: %d of %d (%d without bubbles left out)"
          % (stats_v["n"], len(tb), stats_v["n_undefined"]))

    # named errors
    shutil.rmtree(os.path.join(case, "postProcessing", "outletComposition"))
    try:
        S.outlet_series(case, MASSES)
        check(False, "a case without the outlet function object is refused")
    except S.StudyDataError as e:
        check("outletComposition" in str(e), "no outlet function object: %s" % e)
    shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
