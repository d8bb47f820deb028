"""bfbChem on bad input: every option of every mode given a value that is not a number,
NaN, inf, negative, zero or out of range, missing, twice, empty or very long; unknown
options, species and modes; fractions that do not sum to 1; missing, unreadable and
malformed data files; an unwritable --output and standard output.  Each case must end in
a named error: the exit status of bfbChem's convention (2 usage/input, 3 data/output
file, 4 numerics), a 'bfbChem: error:' message naming the option and what it allows, and
no result on standard output.  The tally counts the cases tried, the named errors, the
aborts without a message, the silent results (exit 0) and the hangs.  A second table runs
valid inputs at the edges of the ranges: each gives finite numbers or a named error.

    test_cli_badinput.py BFBCHEM DATA_DIR"""
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "python"))
from bfbtest import check, finish  # noqa: E402

BIN, DATA = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
TIMEOUT_S = 30
FEED = "CO=0.2,H2=0.6,Ar=0.2"
GAS_MODES = {"equilibrium": [], "rates": [], "pfr": ["--W-over-F", "1"], "transport": []}
T_RANGE = r"\[300, 3500\] K"
P_RANGE = r"\[100, 1e\+07\] Pa"
work = tempfile.mkdtemp(prefix="bfbchem_badinput_")


def gas_args(mode, drop=(), **override):
    """The valid command of a mode as a list of options, one of them replaced or dropped."""
    opts = {"-T": "673", "-p": "101325", "-X": FEED}
    if mode == "pfr":
        opts["--W-over-F"] = "1"
    opts.update(override)
    args = [mode]
    for k, v in opts.items():
        if k not in drop:
            args += [k, v]
    return args


cases = []  # (what, argv, expected exit status, regex the message must match)


def bad(what, args, status, pattern):
    cases.append((what, args, status, pattern))


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


# ---- numbers of every mode ----------------------------------------------------------
NUMBER_OPTIONS = [(m, o) for m in GAS_MODES for o in ("-T", "-p")] + [("pfr", "--W-over-F")] + \
                 [("sutherland", o) for o in ("--Tmin", "--Tmax")]


def with_value(mode, opt, value):
    if mode == "sutherland":
        return ["sutherland", opt, value]
    return gas_args(mode, **{opt: value})


for mode, opt in NUMBER_OPTIONS:
    o = re.escape(opt)
    for v in ("hot", "673K", "", "0x", "1,5", "nan", "-nan"):
        bad("%s %s %r" % (mode, opt, v), with_value(mode, opt, v), 2, r"^bfbChem: error: %s: not a number: '%s'; expected" % (o, re.escape(v)))
    for v in ("inf", "-inf", "1e400", "6" * 5000):
        bad("%s %s %s" % (mode, opt, v[:12]), with_value(mode, opt, v), 2, r"^bfbChem: error: %s: not a finite number: '%s'" % (o, re.escape(v)))
    bad("%s %s without a value" % (mode, opt), ["sutherland", opt] if mode == "sutherland" else
        gas_args(mode, drop=(opt,)) + [opt], 2, r"^bfbChem: error: option %s needs a value: " % o)
    bad("%s %s given twice" % (mode, opt), with_value(mode, opt, "700") + [opt, "700"], 2, r"^bfbChem: error: %s given twice" % o)
    bad("%s %s followed by an option" % (mode, opt), [mode, opt, "--json" if mode != "sutherland" else "--data"]
        + (gas_args(mode, drop=(opt,))[1:] if mode != "sutherland" else ["."]), 2,
        r"^bfbChem: error: option %s needs a value \(.*\), not the option" % o)
for mode in GAS_MODES:
    for v in ("-5", "0", "1e-320", "299.999", "3500.001", "1e300"):
        bad("%s -T %s" % (mode, v), gas_args(mode, **{"-T": v}), 2, r"^bfbChem: error: -T: temperature .* K outside the thermo data range " + T_RANGE)
    for v in ("-5", "0", "99.99", "1.0000001e7", "1e300"):
        bad("%s -p %s" % (mode, v), gas_args(mode, **{"-p": v}), 2, r"^bfbChem: error: -p: pressure .* Pa outside the accepted range " + P_RANGE)
    for opt, what in (("-T", "-T <K>"), ("-p", "-p <Pa>"), ("-X", "-X or -Y")):
        bad("%s without %s" % (mode, opt), gas_args(mode, drop=(opt,)), 2, r"^bfbChem: error: missing %s" % re.escape(what))
for v in ("-1", "-1e-300", "-0.5"):
    bad("pfr --W-over-F %s" % v, gas_args("pfr", **{"--W-over-F": v}), 2, r"^bfbChem: error: --W-over-F %s: must be >= 0 \(.*kg_cat s/mol\)" % re.escape(v))
bad("pfr without --W-over-F", gas_args("pfr", drop=("--W-over-F",)), 2, r"^bfbChem: error: pfr needs --W-over-F <kg_cat s/mol>")
bad("pfr --W-over-F at the step limit", gas_args("pfr", **{"-T": "1000", "-p": "1e7", "-X": "H2=0.999999999,CO=1e-9",
                                                          "--W-over-F": "1e6"}), 4,
    r"^bfbChem: error: pfr --W-over-F 1000000: integrator step limit exceeded")

# sutherland's fit range
SPAN = r"the fit range must be at least 10 K wide \(Tmin \+ 10 K <= Tmax\)"
WITHIN = r"the fit range must lie within the thermo data range " + T_RANGE
for tmin, tmax, pat in (("1000", "300", r"--Tmin 1000 K and --Tmax 300 K: " + SPAN),
                        ("300", "300.000000000001", r"--Tmin 300 K and --Tmax 300.000000000001 K: " + SPAN),
                        ("300", "305", r"--Tmin 300 K and --Tmax 305 K: " + SPAN),
                        ("1200", None, r"--Tmin 1200 K and --Tmax 1000 K \(default\): " + SPAN),
                        (None, "200", r"--Tmin 300 K \(default\) and --Tmax 200 K: " + SPAN),
                        ("200", None, r"--Tmin 200 K and --Tmax 1000 K: " + WITHIN),
                        (None, "4000", r"--Tmin 300 K and --Tmax 4000 K: " + WITHIN),
                        ("-5", None, r"--Tmin -5 K and --Tmax 1000 K: " + WITHIN),
                        ("0", "1000", r"--Tmin 0 K and --Tmax 1000 K: " + WITHIN),
                        ("-1e300", "1e300", r"--Tmin -1e\+300 K and --Tmax 1e\+300 K: " + WITHIN)):
    args = ["sutherland"] + (["--Tmin", tmin] if tmin else []) + (["--Tmax", tmax] if tmax else [])
    bad("sutherland %s" % " ".join(args[1:]), args, 2, r"^bfbChem: error: " + pat)

# ---- compositions -------------------------------------------------------------------
long_entry = "CO=0.2" + "0" * 100000 + ",H2=0.6,Ar=0.2"
for opt in ("-X", "-Y"):
    o = re.escape(opt)
    for v, pat in (("CO=0.2,H2=0.6,N2=0.2", r"unknown species 'N2'; allowed \(any case\): CO H2 CH4 H2O CO2 Ar"),
                   ("", r"no species given"), (" , ", r"no species given"),
                   ("CO", r"composition entry 'CO' is not SPECIES=VALUE"), ("=0.5,H2=0.5", r"composition entry '=0.5' is not SPECIES=VALUE"),
                   ("CO=0.2,co=0.8", r"species 'CO' given twice"), ("CO=-0.2,H2=1.2", r"fraction of CO is negative: -0.2; allowed: \[0, 1\]"),
                   ("CO=1.5,H2=-0.5", r"fraction of CO is '1.5', not a number in \[0, 1\]"), ("CO=nan,H2=1", r"fraction of CO is 'nan'"),
                   ("CO=inf", r"fraction of CO is 'inf'"), ("CO=,H2=1", r"fraction of CO is '', not a number"),
                   ("CO=0.2,H2=0.5,Ar=0.2", r"fractions sum to 0.9, not 1 \(tolerance 1e-6\)"),
                   ("CO=0.2,H2=0.60001,Ar=0.2", r"fractions sum to 1.00001, not 1"), ("CO=0,H2=0", r"fractions sum to 0, not 1"),
                   ("CO=0.5;H2=0.5", r"fraction of CO is '0.5;H2=0.5'"), ("CO=0.2\nH2=0.8", r"fraction of CO is '0.2\nH2=0.8'"),
                   ("CO=1e-400,H2=1", r"fraction of CO is '1e-400'"),
                   ("CO=0.2,H2=0.6,Ar=0.2," + "Xe" * 3000 + "=0", r"unknown species 'XeXeXe[^']{34}\.\.\.' \(6000 characters\)"),
                   (",".join(["CO=0.2,H2=0.6,Ar=0.2"] + ["CO=0"] * 20000), r"species 'CO' given twice"),
                   (long_entry + ",Kr=0", r"unknown species 'Kr'"),
                   ("CO=0." + "1" * 60000, r"fractions sum to 0.111111111, not 1"),
                   ("CO=" + "x" * 60000, r"fraction of CO is 'x{40}\.\.\.' \(60000 characters\), not a number in \[0, 1\]")):
        for mode in ("rates", "transport"):
            bad("%s %s %r" % (mode, opt, v[:40]), gas_args(mode, **{"-X": v}) if opt == "-X" else
                [a if a != "-X" else "-Y" for a in gas_args(mode, **{"-X": v})], 2, r"^bfbChem: error: %s: %s" % (o, pat))
    bad("rates %s without a value" % opt, ["rates", "-T", "673", "-p", "101325", opt], 2, r"^bfbChem: error: option %s needs a value: (mole|mass) fractions" % o)
    bad("rates %s given twice" % opt, ["rates", "-T", "673", "-p", "101325", opt, FEED, opt, FEED], 2, r"^bfbChem: error: %s given twice" % o)
bad("rates -X and -Y", gas_args("rates") + ["-Y", FEED], 2, r"^bfbChem: error: give exactly one of -X and -Y")

# ---- flags, modes, unknown options ----------------------------------------------------
for mode in GAS_MODES:
    base = gas_args(mode)
    for opt in ("--fast", "-t", "T", "-", "--", "", "--json=1", "-T=673", "--W-over-f", "-x", "x" * 10000):
        bad("%s unknown option %r" % (mode, opt[:20]), base + [opt], 2,
            r"^bfbChem: error: unknown option '%s'; the options of %s are -T -p -X -Y" % (re.escape(opt), mode))
    if mode != "transport":
        bad("%s --foam" % mode, base + ["--foam"], 2, r"^bfbChem: error: --foam is for transport only")
    if mode != "equilibrium":
        bad("%s --adiabatic" % mode, base + ["--adiabatic"], 2, r"^bfbChem: error: --adiabatic is for equilibrium only")
    if mode != "pfr":
        bad("%s --W-over-F" % mode, base + ["--W-over-F", "1"], 2, r"^bfbChem: error: --W-over-F is for pfr only")
    for opt in ("--Tmin", "--Tmax"):
        bad("%s %s" % (mode, opt), base + [opt, "400"], 2, r"^bfbChem: error: %s is for sutherland only" % opt)
    bad("%s --json twice" % mode, base + ["--json", "--json"], 2, r"^bfbChem: error: --json given twice")
bad("equilibrium --adiabatic twice", gas_args("equilibrium") + ["--adiabatic"] * 2, 2, r"^bfbChem: error: --adiabatic given twice")
bad("transport --foam --json", gas_args("transport") + ["--foam", "--json"], 2, r"^bfbChem: error: give at most one of --json and --foam")
bad("transport --foam twice", gas_args("transport") + ["--foam"] * 2, 2, r"^bfbChem: error: --foam given twice")
for opt, val in (("-T", "673"), ("-p", "101325"), ("-X", FEED), ("-Y", FEED), ("--json", None), ("--foam", None),
                 ("--adiabatic", None), ("--W-over-F", "1")):
    bad("sutherland %s" % opt, ["sutherland", opt] + ([val] if val else []), 2, r"^bfbChem: error: %s is for .* only" % re.escape(opt))
bad("sutherland unknown option", ["sutherland", "--fit"], 2, r"^bfbChem: error: unknown option '--fit'; the options of sutherland are --Tmin --Tmax --data")
for cmd in ("equilibrate", "RATES", "", "-T", "x" * 10000):
    bad("unknown mode %r" % cmd[:20], [cmd, "-T", "673"], 2,
        r"bfbChem: error: unknown command '%s'; expected one of equilibrium, rates, pfr, transport, sutherland" % re.escape(cmd))
bad("no mode", [], 2, r"bfbChem: error: missing the mode: one of equilibrium, rates, pfr, transport, sutherland")

# ---- data files -----------------------------------------------------------------------
therm = open(os.path.join(DATA, "therm.dat")).read()
tran = open(os.path.join(DATA, "tran.dat")).read()
mech = open(os.path.join(DATA, "methanation.mech")).read()
empty = write("empty.dat", "")
garbage = write("garbage.dat", "binary\xff garbage\x00\x01\n")
os.makedirs(os.path.join(work, "folder.dat"), exist_ok=True)
folder = os.path.join(work, "folder.dat")
long_line = write("long_line.dat", "THERMO\n" + "x" * 700 + "\n")
truncated_therm = write("truncated_therm.dat", "\n".join(therm.splitlines()[:9]) + "\n")
no_h2_tran = write("no_h2_tran.dat", "".join(l + "\n" for l in tran.splitlines() if not l.startswith("H2 ")))
mech_twice = write("twice.mech", mech + "\nT_ref 600\n")
mech_unknown = write("unknown.mech", mech + "\nk_METHANATION 1 2\n")
mech_long_key = write("long_key.mech", mech + "\n" + "k" * 200 + " 1 2\n")
tran_long_name = write("long_name_tran.dat", tran + "\n" + "N" * 100 + " 1 1 1 0 0 x\n")
long_path = os.path.join(work, *(["d" * 200] * 25))
for mode in ("rates", "transport", "sutherland"):
    base = gas_args(mode) if mode != "sutherland" else ["sutherland"]
    for opt, path, pat in (
            ("--therm", "/nonexistent/therm.dat", r"--therm: /nonexistent/therm.dat: cannot open thermo file: No such file"),
            ("--tran", "/nonexistent/tran.dat", r"--tran: /nonexistent/tran.dat: cannot open transport file"),
            ("--mech", "/nonexistent/x.mech", r"--mech: /nonexistent/x.mech: cannot open mechanism file"),
            ("--data", "/nonexistent", r"--data: /nonexistent/therm.dat: cannot open thermo file"),
            ("--data", work, r"--data: .*/therm.dat: cannot open thermo file"),
            ("--therm", empty, r"--therm: .*empty.dat: species CO missing"),
            ("--therm", garbage, r"--therm: .*garbage.dat:1: expected 'THERMO' keyword first"),
            ("--therm", folder, r"--therm: .*folder.dat:1: cannot read: Is a directory"),
            ("--tran", folder, r"--tran: .*folder.dat:1: cannot read: Is a directory"),
            ("--mech", folder, r"--mech: .*folder.dat:1: cannot read: Is a directory"),
            ("--therm", long_line, r"--therm: .*long_line.dat:2: line longer than 510 characters"),
            ("--therm", truncated_therm, r"--therm: .*truncated_therm.dat:\d+: species \S+: record ends early|species \S+ missing"),
            ("--therm", os.path.join(DATA, "tran.dat"), r"--therm: .*tran.dat:\d+: expected 'THERMO' keyword first"),
            ("--tran", no_h2_tran, r"--tran: .*no_h2_tran.dat: species H2 missing"),
            ("--tran", tran_long_name, r"--tran: .*long_name_tran.dat:\d+: species N{100}: expected 6 numbers"),
            ("--mech", os.path.join(DATA, "therm.dat"), r"--mech: .*therm.dat:\d+: unknown keyword 'THERMO'"),
            ("--mech", mech_twice, r"--mech: .*twice.mech:\d+: keyword 'T_ref' given twice"),
            ("--mech", mech_unknown, r"--mech: .*unknown.mech:\d+: unknown keyword 'k_METHANATION'"),
            ("--mech", mech_long_key, r"--mech: .*long_key.mech:\d+: unknown keyword 'k{200}'"),
            ("--therm", long_path, r"--therm: %s: cannot open thermo file: File name too long" % re.escape(long_path)),
            ("--data", long_path, r"--data: %s/therm.dat: cannot open thermo file: File name too long" % re.escape(long_path))):
        bad("%s %s %s" % (mode, opt, os.path.basename(path)[:30]), base + [opt, path], 3, r"^bfbChem: error: " + pat)
    for opt in ("--therm", "--tran", "--mech", "--data", "--output"):
        bad("%s %s ''" % (mode, opt), base + [opt, ""], 2, r"^bfbChem: error: %s: empty path; expected" % opt)
        bad("%s %s without a value" % (mode, opt), base + [opt], 2, r"^bfbChem: error: option %s needs a value: " % opt)
        bad("%s %s twice" % (mode, opt), base + [opt, DATA, opt, DATA], 2, r"^bfbChem: error: %s given twice" % opt)
    for path, pat in (("/nonexistent/out.txt", r"cannot open /nonexistent/out.txt.tmp.\d+: No such file"),
                      (work, r"is a folder; expected the file to write the result to"),
                      ("/proc/version", r"cannot open /proc/version.tmp.\d+"),
                      (os.path.join(empty, "out.txt"), r"cannot open .*empty.dat/out.txt.tmp.\d+: Not a directory"),
                      (long_path, r"cannot open .*: File name too long")):
        bad("%s --output %s" % (mode, os.path.basename(path)[:30]), base + ["--output", path], 3,
            r"^bfbChem: error: --output %s: %s" % (re.escape(path), pat))
STDOUT_FULL = "standard output is /dev/full"
for mode in ("rates", "transport", "sutherland"):
    bad("%s, %s" % (mode, STDOUT_FULL), gas_args(mode) if mode != "sutherland" else ["sutherland"], 3,
        r"^bfbChem: error: cannot write the result to standard output: No space left on device")


# ---- run and tally --------------------------------------------------------------------
def run(args, stdout_full=False):
    out = open("/dev/full", "w") if stdout_full else subprocess.PIPE
    try:
        r = subprocess.run([BIN] + args, stdout=out, stderr=subprocess.PIPE, timeout=TIMEOUT_S, cwd=work)
    finally:
        if stdout_full:
            out.close()
    return r.returncode, (r.stdout or b"").decode(errors="replace"), r.stderr.decode(errors="replace")


tally = dict(tried=0, named=0, aborts_without_message=0, silent_results=0, hangs=0, unnamed=0)
for what, args, status, pattern in cases:
    tally["tried"] += 1
    try:
        rc, out, err = run(args, stdout_full=STDOUT_FULL in what)
    except subprocess.TimeoutExpired:
        tally["hangs"] += 1
        check(False, "%s: no answer within %d s" % (what, TIMEOUT_S))
        continue
    first = next((l for l in err.splitlines() if l.startswith("bfbChem: error: ")), "")
    if rc == 0:
        tally["silent_results"] += 1
        check(False, "%s: exit 0 (a result, no error): %s" % (what, out[:200]))
    elif rc < 0 or not first:
        tally["aborts_without_message"] += 1
        check(False, "%s: exit %d without a 'bfbChem: error:' message: %s" % (what, rc, err[:300]))
    elif rc == status and re.search(pattern, err, re.M) and not out:
        tally["named"] += 1
        check(True, "%s: exit %d, %s" % (what, rc, first[:160] + ("..." if len(first) > 160 else "")))
    else:
        tally["unnamed"] += 1
        check(False, "%s: exit %d (expected %d), message '%s' does not match '%s'%s" % (
            what, rc, status, first[:300], pattern[:120], ", output: " + out[:100] if out else ""))

# ---- valid inputs at the edges: finite numbers or a named error ------------------------
edges = dict(tried=0, finite=0, named=0, bad=0)
NUMBER = re.compile(r"(?<![A-Za-z_])(nan|inf)(?![A-Za-z_])", re.I)
for mode in ("equilibrium", "equilibrium --adiabatic", "rates", "pfr --W-over-F 1e-300", "pfr --W-over-F 5e-324", "pfr --W-over-F 1e4", "transport",
             "transport --foam"):
    for T in ("300", "3500", "300.0000001", "1000"):
        for p in ("100", "1e7"):
            for X in ("CO=1", "H2=1", "CH4=1", "H2O=1", "CO2=1", "Ar=1", FEED, "CO=0.5,H2O=0.5", "CH4=0.5,H2O=0.5",
                      "CO=1e-300,H2=1", "H2=0.999999999,CO=1e-9"):
                edges["tried"] += 1
                args = mode.split() + ["-T", T, "-p", p, "-X", X]
                try:
                    rc, out, err = run(args)
                except subprocess.TimeoutExpired:
                    edges["bad"] += 1
                    check(False, "edge %s: no answer within %d s" % (" ".join(args), TIMEOUT_S))
                    continue
                if rc == 0 and out and not NUMBER.search(out.split("\n// from", 1)[-1]):
                    edges["finite"] += 1
                elif rc in (2, 4) and err.startswith("bfbChem: error: ") and not out:
                    edges["named"] += 1
                    print("edge %s: exit %d, %s" % (" ".join(args), rc, err.strip()[:200]))
                else:
                    edges["bad"] += 1
                    check(False, "edge %s: exit %d, output '%s', error '%s'" % (" ".join(args), rc, out[:200], err[:200]))
for Tmin, Tmax in (("300", "310"), ("300", "3500"), ("3490", "3500"), ("300", "300.00001e1")):
    edges["tried"] += 1
    rc, out, err = run(["sutherland", "--Tmin", Tmin, "--Tmax", Tmax])
    ok = rc == 0 and not NUMBER.search(out.split("\n", 3)[-1])
    edges["finite" if ok else "bad"] += 1
    check(ok, "edge sutherland --Tmin %s --Tmax %s: exit %d, %s" % (Tmin, Tmax, rc, err.strip()[:200]))

print("tally: %(tried)d bad inputs tried: %(named)d named errors, %(aborts_without_message)d aborts without a "
      "message, %(silent_results)d silent results, %(hangs)d hangs, %(unnamed)d errors not naming the option or "
      "with the wrong exit status" % tally)
print("edges: %(tried)d valid inputs at the range limits: %(finite)d finite results, %(named)d named errors, "
      "%(bad)d otherwise" % edges)
check(tally["named"] == tally["tried"], "every bad input gives a named error (%d of %d)" % (tally["named"], tally["tried"]))
check(edges["bad"] == 0, "every input at the range limits gives finite numbers or a named error")
finish()
