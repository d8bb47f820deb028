#!/usr/bin/python3
"""bfbStudyCompare on constructed studies: each verdict (valid, not valid, unresolved, no
interval) where its definition puts it, the tolerances' kinds (relative to the reference
mean, absolute for the phase shares), a statistic without a tolerance listed without a
verdict, and named errors (a missing study, no case in common, a case not in both)."""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(HERE, ".."))
from bfbtest import check, finish  # noqa: E402
import bfbStudyCompare as C  # noqa: E402


def study(stats):
    return {"format_version": 1, "cases": {"1": {"stats": stats}}}


def stat(mean, ci95):
    return {"mean": mean, "ci95": ci95, "std": 1.0, "n": 100, "n_eff": 50}


def main():
    nan = float("nan")
    ref = study({"H_bed_m": stat(6.0e-3, 0.2e-3), "N_b": stat(2.0, 0.1), "frac_BP": stat(0.27, 0.01),
                 "Y_CH4": stat(0.19, 0.005), "Re_BP": stat(0.2, 0.004), "T_diff_K": stat(-0.2, 0.1),
                 "V_b_m3": stat(1e-9, nan)})
    setting = study({"H_bed_m": stat(6.1e-3, 0.2e-3), "N_b": stat(2.5, 0.1), "frac_BP": stat(0.28, 0.01),
                     "Y_CH4": stat(0.19, 0.005), "Re_BP": stat(0.201, 0.004), "T_diff_K": stat(0.1, 0.1),
                     "V_b_m3": stat(1e-9, 1e-10)})
    rows = {r[1]: r for r in C.compare(ref, setting)}
    # H_bed: d 0.1 mm, h 0.28 mm, tol 0.6 mm: 0.38 <= 0.6
    check(rows["H_bed_m"][7] == "valid" and abs(rows["H_bed_m"][5] - 0.2828e-3) < 1e-6,
          "H_bed: |d| + h = %.2g <= tol %.2g: valid" % (abs(rows["H_bed_m"][4]) + rows["H_bed_m"][5],
                                                       rows["H_bed_m"][6]))
    check(rows["N_b"][7] == "not valid", "N_b: d 0.5 outside tol 0.2 with h 0.14: not valid")
    check(rows["frac_BP"][7] == "valid" and rows["frac_BP"][6] == 0.03,
          "frac_BP: an absolute tolerance of 0.03 (d 0.01, h 0.014): valid")
    # Y_CH4: h = 0.0071 > tol 0.0038 even with d = 0
    check(rows["Y_CH4"][7] == "unresolved", "Y_CH4: h %.2g above tol %.2g: unresolved, though d = 0"
          % (rows["Y_CH4"][5], rows["Y_CH4"][6]))
    check(rows["Re_BP"][7] == "valid" and abs(rows["Re_BP"][6] - 0.01) < 1e-12, "Re_BP: 5% of the mean, valid")
    check(rows["T_diff_K"][7] == "" and rows["T_diff_K"][6] is None, "T_diff: no tolerance stated, no verdict")
    check(rows["V_b_m3"][7] == "no interval", "V_b: the reference has no interval: no verdict but that")
    text = C.table(C.compare(ref, setting), "hooke", "lsd")
    check("| 1 | Y_CH4 |" in text and "Verdicts: no interval 1, not valid 1, unresolved 1, valid 3." in text
          and "outside their 95% interval: 2 of the 6 statistics" in text,
          "the table and its tally")
    work = tempfile.mkdtemp(prefix="bfb_study_compare_")
    a, b = os.path.join(work, "a.json"), os.path.join(work, "b.json")
    json.dump(ref, open(a, "w"))
    json.dump(dict(setting, cases={"2": setting["cases"]["1"]}), open(b, "w"))
    tool = os.path.join(HERE, "..", "bfbStudyCompare.py")
    for args, words in ((["-reference", a, "-setting", os.path.join(work, "none")], "-setting"),
                        (["-reference", a, "-setting", b], "no case in common"),
                        (["-reference", a, "-setting", a, "-cases", "1,3"], "case 3 is not in both")):
        p = subprocess.run([sys.executable, tool] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True)
        check(p.returncode == 2 and words in p.stdout, "named error: %s" % p.stdout.strip())
    out = os.path.join(work, "same.md")
    p = subprocess.run([sys.executable, tool, "-reference", a, "-setting", a, "-out", out])
    check(p.returncode == 0 and "not valid" not in open(out).read(), "a study against itself: nothing not valid")
    finish()


if __name__ == "__main__":
    main()
