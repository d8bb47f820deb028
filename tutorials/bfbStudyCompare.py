#!/usr/bin/python3
"""bfbStudyCompare -reference DIR -setting DIR [-cases 1,4] [-out FILE.md]

The error of a setting against a reference, statistic by statistic, from two studies of
the same cases (each DIR a study folder with its study.json, or the file itself; both from
tutorials/methanationBFB/Allrun-study): for every case and statistic, the setting's mean
minus the reference's, d, and the 95% interval of d, h = sqrt(h_ref^2 + h_set^2) from the
two autocorrelation-aware intervals (the runs are independent: their bubbles decorrelate
within a window).  Against a stated tolerance tol:

  valid       |d| + h <= tol: the setting keeps the statistic, shown with 95% confidence;
  not valid   |d| + h > tol and h <= tol (outside it if |d| > h: a resolved difference);
  unresolved  h > tol: the runs are too short to tell, whatever d is (never valid);
  no interval either run has no interval (fewer than 20 effective samples).

Tolerances: 10% of the reference mean for H_bed, N_b, V_b and d_b; 0.03 absolute for the
phase shares; 5% for Re_p and Nu_p (every phase and the bed); 2% relative for the outlet
Y of CH4, CO2 and H2O.  The other statistics are listed with d and h and no verdict.
Writes a Markdown table (to -out, atomically, or to stdout) and returns 2 on bad input."""
import argparse
import json
import math
import os
import sys

# statistic -> (kind, tolerance): kind 'relative' (of the reference mean) or 'absolute'
TOLERANCES = {"H_bed_m": ("relative", 0.10), "N_b": ("relative", 0.10), "V_b_m3": ("relative", 0.10),
              "d_b_m": ("relative", 0.10),
              "frac_BP": ("absolute", 0.03), "frac_IP": ("absolute", 0.03), "frac_EP": ("absolute", 0.03),
              "Y_CH4": ("relative", 0.02), "Y_CO2": ("relative", 0.02), "Y_H2O": ("relative", 0.02)}
for _p in ("BP", "IP", "EP", "mean"):
    TOLERANCES["Re_" + _p] = ("relative", 0.05)
    TOLERANCES["Nu_" + _p] = ("relative", 0.05)


class CompareError(ValueError):
    """Bad input: named, nothing written."""


def load(path, role):
    f = os.path.join(path, "study.json") if os.path.isdir(path) else path
    try:
        with open(f) as fh:
            d = json.load(fh)
    except (OSError, ValueError) as e:
        raise CompareError("-%s %s: no readable study.json (%s)" % (role, path, e))
    if not isinstance(d.get("cases"), dict):
        raise CompareError("-%s %s: not a study.json of Allrun-study (no 'cases')" % (role, f))
    return d


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def verdict(stat, ref, setting):
    """(d, h, tol, verdict) of one statistic; tol None without a stated tolerance."""
    d = setting["mean"] - ref["mean"]
    h1, h2 = ref.get("ci95"), setting.get("ci95")
    h = math.hypot(h1, h2) if finite(h1) and finite(h2) else float("nan")
    rule = TOLERANCES.get(stat)
    tol = None
    if rule:
        tol = rule[1] * abs(ref["mean"]) if rule[0] == "relative" else rule[1]
    if tol is None:
        return d, h, None, ""
    if not math.isfinite(h):
        return d, h, tol, "no interval"
    if h > tol:
        return d, h, tol, "unresolved"
    return d, h, tol, "valid" if abs(d) + h <= tol else "not valid"


def compare(reference, setting, cases=None):
    """Rows (case, stat, ref mean, setting mean, d, h, tol, verdict) for the cases in both."""
    common = sorted(set(reference["cases"]) & set(setting["cases"]), key=int)
    if cases:
        missing = [c for c in cases if c not in common]
        if missing:
            raise CompareError("-cases: case %s is not in both studies (both hold %s)"
                               % (",".join(missing), ",".join(common) or "none"))
        common = cases
    if not common:
        raise CompareError("the studies have no case in common")
    rows = []
    for case in common:
        r, s = reference["cases"][case]["stats"], setting["cases"][case]["stats"]
        for stat in sorted(set(r) & set(s)):
            if not (finite(r[stat].get("mean")) and finite(s[stat].get("mean"))):
                continue
            d, h, tol, v = verdict(stat, r[stat], s[stat])
            rows.append((case, stat, r[stat]["mean"], s[stat]["mean"], d, h, tol, v))
    return rows


def table(rows, reference_label, setting_label):
    """The Markdown table; 'outside' marks a difference outside its interval (|d| > h)."""
    out = ["| case | statistic | %s | %s | difference | 95%% interval | outside | tolerance | verdict |"
           % (reference_label, setting_label), "|---|---|---|---|---|---|---|---|---|"]
    for case, stat, a, b, d, h, tol, v in rows:
        out.append("| %s | %s | %.4g | %.4g | %.3g | %s | %s | %s | %s |" % (
            case, stat, a, b, d, "+-%.3g" % h if math.isfinite(h) else "none",
            ("yes" if abs(d) > h else "") if math.isfinite(h) else "-", "%.3g" % tol if tol else "-", v))
    counts = {}
    for r in rows:
        if r[7]:
            counts[r[7]] = counts.get(r[7], 0) + 1
    judged = [r for r in rows if math.isfinite(r[5])]
    outside = sum(1 for r in judged if abs(r[4]) > r[5])
    out += ["", "Verdicts: " + (", ".join("%s %d" % (k, counts[k]) for k in sorted(counts)) or "none") + ".",
            "Differences outside their 95%% interval: %d of the %d statistics with an interval (by chance alone "
            "about %.1f would be)." % (outside, len(judged), 0.05 * len(judged))]
    return "\n".join(out) + "\n"


def main(argv):
    ap = argparse.ArgumentParser(prog="bfbStudyCompare", description=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-reference", required=True)
    ap.add_argument("-setting", required=True)
    ap.add_argument("-cases", default=None)
    ap.add_argument("-label", default="reference,setting", help="the two columns' names")
    ap.add_argument("-out", default=None)
    a = ap.parse_args(argv)
    try:
        labels = a.label.split(",")
        if len(labels) != 2:
            raise CompareError("-label %s: two names, comma-separated" % a.label)
        ref, setting = load(a.reference, "reference"), load(a.setting, "setting")
        cases = [c.strip() for c in a.cases.split(",") if c.strip()] if a.cases else None
        text = table(compare(ref, setting, cases), *labels)
    except CompareError as e:
        print("bfbStudyCompare: error: %s" % e, file=sys.stderr)
        return 2
    if a.out:
        tmp = a.out + ".tmp.%d" % os.getpid()
        with open(tmp, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, a.out)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
