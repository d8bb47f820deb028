"""The parametric study's outputs: study.json (format_version 1, documented in
tutorials/methanationBFB/README.md) and report.md (the paper's Tables 4 and 5 with our
numbers and their 95% intervals, the outlet composition, the windows and the cost)."""
import json
import math
import os

from bfbStudyStats import NOT_YET, finite_or_none

FORMAT_VERSION = 1
BASE_CASE = 1
PARAMETERS = (("T0_K", "T0 = %g K"), ("U_g_m_s", "U_g = %g m/s"), ("d_p_m", "d_p = %g mm"))


def _atomic_write(path, text):
    tmp = path + ".tmp.%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_study_json(path, variant, results):
    """results: {case: case_statistics(...) plus T0_K, U_g_m_s, d_p_m, cost_core_s}."""
    cases = {}
    for case, r in sorted(results.items()):
        stats = {}
        for name, s in sorted(r["stats"].items()):
            stats[name] = {k: (finite_or_none(s[k]) if k != "n" else int(s[k]))
                           for k in ("mean", "std", "ci95", "n", "n_eff")}
            if s.get("reason"):
                stats[name]["reason"] = s["reason"]
        cases[str(case)] = dict(T0_K=r["T0_K"], U_g_m_s=r["U_g_m_s"], d_p_m=r["d_p_m"],
                                window_s=[float(x) for x in r["window_s"]], window_rule=r["window_rule"],
                                cost_core_s=float(r["cost_core_s"]), stats=stats,
                                not_available=sorted(r["not_available"]))
    _atomic_write(path, json.dumps(dict(format_version=FORMAT_VERSION, variant=variant, cases=cases),
                                   indent=1, sort_keys=True) + "\n")


def differs_from_base(r):
    """The Table 3 parameter in which a case differs from the base case (1)."""
    base = dict(T0_K=673, U_g_m_s=0.165, d_p_m=1.25e-4)
    for key, fmt in PARAMETERS:
        if abs(r[key] - base[key]) > 1e-12 * max(1.0, abs(base[key])):
            return fmt % (r[key] * 1e3 if key == "d_p_m" else r[key])
    return "base case"


def value(s, scale=1.0, digits=3):
    """'mean +- ci' (scaled), or the mean and why it has no interval."""
    if s is None or s.get("mean") is None or not math.isfinite(s["mean"]):
        return "n/a"
    mean = "%.*g" % (digits, s["mean"] * scale)
    if s.get("ci95") is None:
        return "%s (no CI: n_eff %.1f)" % (mean, s["n_eff"] or 0.0)
    return "%s +- %.2g" % (mean, s["ci95"] * scale)


# the quantities whose intervals the study must bring within 10% of their means
PRECISION_NAMES = ("H_bed_m", "frac_BP", "frac_IP", "frac_EP", "Y_CH4")


def relative(s):
    """ci95/|mean| in %, or why there is none."""
    if not s or s.get("mean") is None:
        return "-"
    if s.get("ci95") is None:
        return "no CI (n_eff %.1f)" % (s.get("n_eff") or 0.0)
    return "%.1f%%" % (100 * s["ci95"] / abs(s["mean"])) if s["mean"] else "-"


def write_report(path, a, results, figures=()):
    lines = ["# The parametric study (Table 3), %s variant" % a.variant, "",
             "Values are time averages over each case's window with their 95% confidence interval "
             "(tutorials/bfbTimeAverage.py: autocorrelation-aware; no interval below 20 effective samples).", "",
             ] + (["Not finished yet (collected with -collect): cases %s." % ", ".join(map(str, a.unfinished)), ""]
                  if getattr(a, "unfinished", None) else []) + [
             "## Table 4: bed expansion height", "",
             "| case | differs from the base case | H_bed (mm) | dH (mm) |", "|---|---|---|---|"]
    for case, r in sorted(results.items()):
        s = r["stats"]
        lines.append("| %d | %s | %s | %s |" % (case, differs_from_base(r), value(s.get("H_bed_m"), 1e3),
                                               value(s.get("dH_m"), 1e3)))
    lines += ["", "## Table 5: particles in the bubble (BP), intermediate (IP) and emulsion (EP) phases", "",
              "| case | phase | particles (%) | number-averaged Re_p | number-averaged Nu_p |", "|---|---|---|---|---|"]
    for case, r in sorted(results.items()):
        for phase in ("BP", "IP", "EP"):
            st = r["stats"]
            lines.append("| %d | %s | %s | %s | %s |" % (case, phase, value(st.get("frac_" + phase), 100),
                                                         value(st.get("Re_" + phase)), value(st.get("Nu_" + phase))))
        lines.append("| %d | bed | 100 | %s | %s |" % (case, value(r["stats"].get("Re_mean")),
                                                      value(r["stats"].get("Nu_mean"))))
    lines += ["", "## Bubbles and outlet", "",
              "| case | N_b | V_b (mm3) | d_b (mm) | B/E | T_diff (K) | q_gp per particle (W) | Y_CH4 | X_CH4 | X_CO |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for case, r in sorted(results.items()):
        s = r["stats"]
        lines.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            case, value(s.get("N_b")), value(s.get("V_b_m3"), 1e9), value(s.get("d_b_m"), 1e3),
            value(s.get("BE_ratio")), value(s.get("T_diff_K")), value(s.get("q_particle_W")),
            value(s.get("Y_CH4")), value(s.get("X_CH4")),
            value(s.get("X_CO"))))
    lines += ["", "## Precision: the 95% interval relative to the mean (the study's target: within 10%)", "",
              "| case | " + " | ".join(PRECISION_NAMES) + " |", "|---|" + "---|" * len(PRECISION_NAMES)]
    for case, r in sorted(results.items()):
        lines.append("| %d | %s |" % (case, " | ".join(relative(r["stats"].get(n)) for n in PRECISION_NAMES)))
    lines += ["", "## Settings, windows and cost", "",
              "End time %g s, written every %g s, %d rank(s) per case." % (a.endTime, a.writeInterval, a.np), "",
              "| case | T0 (K) | U_g (m/s) | d_p (mm) | window (s) | window rule | cost (core s) |",
              "|---|---|---|---|---|---|---|"]
    for case, r in sorted(results.items()):
        lines.append("| %d | %g | %g | %g | %.4g - %.4g | %s | %.0f |" % (
            case, r["T0_K"], r["U_g_m_s"], r["d_p_m"] * 1e3, r["window_s"][0], r["window_s"][1], r["window_rule"],
            r["cost_core_s"]))
    if figures:
        lines += ["", "## Figures", ""] + ["![%s](%s)" % (f[:-4], f) for f in figures]
    if NOT_YET:
        lines += ["", "Not computed yet (in study.json's not_available): %s." % ", ".join(NOT_YET)]
    lines.append("")
    _atomic_write(path, "\n".join(lines))
