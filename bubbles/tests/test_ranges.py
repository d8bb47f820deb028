"""Values outside their physical range: every numeric option, every field and every
particle quantity bfbBubbles reads, tried with out-of-range, non-finite and unit-mistaken
values on a small synthetic case. Each must exit non-zero with a message that names the
option / file (with line and byte, the cell or particle) and the allowed range, and write
no output. Fractions within the documented round-off tolerance (1e-6) of [0, 1] are
clipped, counted in the log and perTime/n_clipped, and the output holds no NaN or inf
that the clean run does not hold. The tally of the sweep is printed at the end."""
import gzip
import os
import re
import shutil
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
TIMEOUT = 20
m = fc.hex_mesh(np.linspace(0, 0.01, 11), np.linspace(0, 0.02, 21), [0, 1e-3])
n = m.ncells
ctr, vol = m.geometry()
TIMES = ("0", "0.1", "0.2")
SPECIES = {"CO": 0.1, "H2": 0.05, "CH4": 0.2, "H2O": 0.15, "CO2": 0.05, "Ar": 0.45}


def gas_fraction(t):
    e = np.where(ctr[:, 1] < 0.012, 0.45, 1.0)
    if t != "0":
        yc = 0.003 + 0.02 * float(t)
        e[(ctr[:, 0] - 0.005) ** 2 + (ctr[:, 1] - yc) ** 2 < 0.002 ** 2] = 0.95
    return e


def particles(case, t, **change):
    rng = np.random.default_rng(int(float(t) * 10))
    N = 300
    cells = rng.integers(0, n, N)
    d = {"cells": cells, "Re": rng.uniform(0, 2, N), "Nu": 2 + rng.uniform(0, 1, N),
         "q": [rng.normal(0, 1e-4, N) for _ in range(4)]}
    for k, v in change.items():
        if k in ("q_gp", "q_pp", "q_pgp", "q_rad"):
            d["q"][("q_gp", "q_pp", "q_pgp", "q_rad").index(k)][v[0]] = v[1]
        else:
            d[k][v[0]] = v[1]
    fc.write_particles(os.path.join(case, t, "particles.h5"), d["cells"], d["Re"], d["Nu"], d["q"],
                       gas_fraction(t)[np.clip(d["cells"], 0, n - 1)], time=float(t))


base = fc.workdir("ranges_base")
fc.write_mesh(base, m)
for t in TIMES:
    fc.write_field(base, t, "voidfraction", gas_fraction(t), m)
    fc.write_field(base, t, "T", 673 + 10 * ctr[:, 1] / 0.02, m)
    fc.write_field(base, t, "alpha.particles", 1 - gas_fraction(t), m)
    for s, y in SPECIES.items():
        fc.write_field(base, t, s, np.full(n, y), m)
    if t != "0":
        particles(base, t)
GAS = ["-U", "0.165", "-dp", "125e-6", "-rhop", "1680", "-rhog", "0.35", "-mug", "3.2e-5"]


def fresh(name, mutate=None):
    case = os.path.join(os.path.dirname(base), "ranges_" + name)
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(base, case)
    if mutate:
        mutate(case)
    return case


def run(case, args, gas=GAS):
    out = os.path.join(case, "out")
    return fc.run_timed(["-case", case, "-quiet", "-output", out] + list(gas) + list(args), TIMEOUT), out


def h5_values(out):
    vals = {}
    with h5py.File(os.path.join(out, "bubbles.h5"), "r") as f:
        f.visititems(lambda k, v: vals.__setitem__(k, np.asarray(v[()], float))
                     if isinstance(v, h5py.Dataset) and v.dtype.kind in "fiu" else None)
    return vals


def csv_columns(out, name):
    lines = open(os.path.join(out, name)).read().splitlines()
    head = lines[0].split(",")
    rows = [l.split(",") for l in lines[1:]]
    return {h: [r[k] for r in rows] for k, h in enumerate(head)}


# the clean run: which datasets and CSV columns are finite by construction
r, out = run(fresh("clean"), [])
check(r is not None and r.returncode == 0, "clean run: exit %s %s" % (r and r.returncode, r and r.stderr[-300:]))
clean = h5_values(out)
finite_sets = {k for k, v in clean.items() if np.all(np.isfinite(v))}
clean_csv = {n_: csv_columns(out, n_) for n_ in ("bubbles_summary.csv", "bubbles_averages.csv")}
finite_cols = {(f, c) for f, cols in clean_csv.items() for c, v in cols.items()
               if all(x.lower() not in ("nan", "inf", "-inf") for x in v)}


def garbage(out):
    """What is wrong with an exit-0 output: NaN/inf where the clean run has none, inf
    anywhere, gas volumes above the cells', fractions outside [0, 1]."""
    bad = []
    v = h5_values(out)
    for k, a in v.items():
        if np.any(np.isinf(a)):
            bad.append("%s holds inf" % k)
        elif k in finite_sets and not np.all(np.isfinite(a)):
            bad.append("%s holds NaN" % k)
    b = "bubbles/"
    if len(v.get(b + "V_gas", [])) and np.any(v[b + "V_gas"] > v[b + "V_cells"] * (1 + 1e-12)):
        bad.append("V_gas > V_cells")
    for k in ("eps_mean", "eps_min") + tuple("Y_" + s for s in SPECIES):
        a = v.get(b + k, np.zeros(0))
        if np.any((a < 0) | (a > 1)):
            bad.append("%s outside [0, 1]" % k)
    for f in clean_csv:
        for c, col in csv_columns(out, f).items():
            if any(x.lower() in ("inf", "-inf") for x in col) or ((f, c) in finite_cols and any(
                    x.lower() == "nan" for x in col)):
                bad.append("%s column %s not finite" % (f, c))
    state, info = fc.output_set_state(out)
    if state != "complete":
        bad.append("output set %s: %s" % (state, info))
    return bad


tally = {"tried": 0, "named": 0, "unnamed": 0, "abort": 0, "silent": 0, "hang": 0}


def bad(name, args=(), patterns=(), mutate=None, gas=GAS):
    """One bad input: a named error (all patterns in stderr, exit > 0, no output written)."""
    case = fresh(re.sub(r"[^A-Za-z0-9]+", "_", name), mutate)
    r, out = run(case, args, gas)
    tally["tried"] += 1
    if r is None:
        kind, what = "hang", "no exit within %d s" % TIMEOUT
    elif r.returncode < 0 or (r.returncode != 0 and "error:" not in r.stderr):
        kind, what = "abort", "exit %d without a message: %s" % (r.returncode, r.stderr[-200:])
    elif r.returncode == 0:
        g = garbage(out)
        kind, what = "silent", "exit 0 (%s)" % ("; ".join(g[:4]) if g else "output looks clean, but the input is out of range")
    else:
        missing = [p for p in patterns if not re.search(p, r.stderr)]
        kind = "unnamed" if missing else "named"
        errors = [l for l in r.stderr.splitlines() if "error:" in l]
        what = " | ".join(errors)[:500] + (" [missing: %s]" % missing if missing else "")
        if os.path.exists(os.path.join(out, "bubbles.h5")):
            kind, what = "silent", "error but an output written: " + what
    tally[kind] += 1
    check(kind == "named", "%s: %s: %s" % (name, kind, what))
    if kind == "named":
        shutil.rmtree(case)             # about 0.4 MB per input; a failing one is kept for a look


def set_field(t, name, change=None, uniform=None, binary=False, gz=False, values=None):
    def mutate(case):
        v = values(t) if values else (gas_fraction(t) if name == "voidfraction" else None)
        if v is None:
            v = {"T": 673 + 10 * ctr[:, 1] / 0.02, "alpha.particles": 1 - gas_fraction(t)}.get(name)
        if v is None:
            v = np.full(n, SPECIES[name])
        v = v.copy()
        for c, x in (change or {}).items():
            v[c] = x
        for p in (os.path.join(case, t, name), os.path.join(case, t, name + ".gz")):
            if os.path.exists(p):
                os.remove(p)
        fc.write_field(case, t, name, v, m, binary=binary, gz=gz, uniform=uniform)
    return mutate


FILE_POS = r":\d+ \(byte \d+\)"      # ASCII: file:line (byte B)
BIN_POS = r": byte \d+"

# ------------------------------------------------------------------ options
RANGE = {  # option: (allowed-range text in the message, bad values)
    "-threshold": (r"\[0\.6, 0\.9\]", ["0.95", "0.5", "-0.1", "nan", "inf"]),
    "-bedVoidage": (r"\(0, 1\)", ["0", "1", "1.5", "-0.3", "nan"]),
    "-H0": (r"\[0, inf\)", ["-0.01", "-inf"]),
    "-U": (r"\(0, inf\)", ["0", "-0.165", "nan"]),
    "-Umf": (r"\(0, inf\)", ["0", "-0.01", "inf"]),
    "-dp": (r"\(0, 0\.1\]", ["0", "-125e-6", "125", "0.125", "inf"]),
    "-rhop": (r"\(0, 25000\]", ["0", "-1680", "1.68e6", "nan"]),
    "-rhog": (r"\(0, inf\)", ["0", "-0.35", "inf"]),
    "-mug": (r"\(0, 0\.001\]", ["0", "-3.2e-5", "0.032", "nan"]),
    "-area": (r"\(0, inf\)", ["0", "-2.5e-6", "nan"]),
    "-A0": (r"\[0, inf\)", ["-1e-6", "inf"]),
    "-settledTime": (r"\(-inf, inf\)", ["nan", "inf"]),
}
for opt, (rng_text, values) in RANGE.items():
    for v in values:
        bad("%s %s" % (opt, v), [opt, v], [re.escape(opt) + " " + re.escape(v), rng_text])
FEED = ["-feed", "CO=0.2,H2=0.6,Ar=0.2"]
for v in ("-5", "0", "nan"):
    bad("-T0 %s" % v, ["-T0", v] + FEED, [r"-T0 " + re.escape(v), r"\(0, inf\)"])
bad("-T0 10 (below the thermo data)", ["-T0", "10"] + FEED, [r"-T0 10 K", r"\[300, 3500\] K"])
bad("-T0 1e5 (above the thermo data)", ["-T0", "1e5"] + FEED, [r"-T0 100000 K", r"\[300, 3500\] K"])
for v in ("0", "-101325"):
    bad("-p %s" % v, ["-T0", "673", "-p", v] + FEED, [r"-p " + re.escape(v), r"\(0, inf\)"])
bad("-p 1e9 (above libbfbchem's)", ["-T0", "673", "-p", "1e9"] + FEED, [r"-p 1e\+09 Pa", r"\[100, 1e\+07\] Pa"])
bad("-feed negative fraction", ["-T0", "673", "-feed", "CO=-0.2,H2=0.6,Ar=0.6"], [r"-feed", r"CO", r"negative"])
bad("-feed fraction 1.5", ["-T0", "673", "-feed", "CO=1.5"], [r"-feed", r"CO", r"\[0, 1\]"])
bad("-bins 0", ["-bins", "0"], [r"-bins 0", r"\[1, 1000000\]"])
bad("-bins 2.5", ["-bins", "2.5"], [r"-bins 2\.5", r"\[1, 1000000\]"])
bad("-bins 1000 (more sections than cell rows)", ["-bins", "1000"], [r"-bins 1000", r"holds no cell centre",
                                                                    r"about 20 cell rows"])
bad("-bins nan", ["-bins", "nan"], [r"-bins nan", r"\[1, 1000000\]"])
bad("-profileBins 0", ["-profileBins", "0"], [r"-profileBins 0", r"\[1, 100000\]"])
bad("-profileBins -3", ["-profileBins", "-3"], [r"-profileBins -3", r"\[1, 100000\]"])
bad("-profileBins 1e9", ["-profileBins", "1e9"], [r"-profileBins 1e9", r"\[1, 100000\]"])
bad("-phaseThresholds 0.4 0.2", ["-phaseThresholds", "0.4", "0.2"], [r"-phaseThresholds 0\.4 0\.2", r"0 < A < B < 1"])
bad("-phaseThresholds 0 0.4", ["-phaseThresholds", "0", "0.4"], [r"-phaseThresholds 0 0\.4", r"0 < A < B < 1"])
bad("-phaseThresholds 0.2 1", ["-phaseThresholds", "0.2", "1"], [r"-phaseThresholds 0\.2 1", r"0 < A < B < 1"])
bad("-phaseThresholds nan 0.4", ["-phaseThresholds", "nan", "0.4"], [r"-phaseThresholds nan 0\.4", r"two finite numbers",
                                                                        r"0 < A < B < 1"])
bad("-H0 above the mesh", ["-H0", "0.5"], [r"-H0 0\.5 m", r"\[0, 0\.02\] m"])
bad("-A0 above the bed area", ["-A0", "1e-3"], [r"-A0 0\.001 m2", r"allowed: \[0, 1e-05\]"])
bad("-A0 above -area", ["-area", "1e-4", "-A0", "2e-4"], [r"-A0 0\.0002 m2", r"allowed: \[0, 0\.0001\]"])
bad("-U below U_mf (given)", ["-Umf", "0.2"], [r"-U 0\.165 m/s", r"U_mf = 0\.2 m/s", r"\(0\.2, inf\)"])
bad("-U below U_mf (Wen-Yu)", ["-dp", "0.05"], [r"-U 0\.165 m/s", r"U_mf = .* m/s \(Wen-Yu\)", r"allowed: -U in \("])
bad("gas denser than the particles", ["-rhop", "0.2"], [r"-rhop 0\.2 kg/m3", r"denser than the gas", r"\(0\.35, 25000\]"])
bad("gas (libbfbchem) denser than the particles", ["-rhop", "0.2", "-T0", "673"] + FEED,
    [r"-rhop 0\.2 kg/m3", r"denser than the gas", r"rho_g = 0\.2\d+ kg/m3 \(libbfbchem", r"25000\]"],
    gas=["-U", "0.165", "-dp", "125e-6"])
bad("-average empty window", ["-average", "5:6"], [r"-average 5:6", r"empty window", r"0 \.\. 0\.2"])
bad("-average reversed", ["-average", "0.2:0.1"], [r"-average 0\.2:0\.1", r"T0 <= T1"])
bad("-average nan:0.2", ["-average", "nan:0.2"], [r"-average nan:0\.2", r"start 'nan' is not a finite time",
                                                  r"T0 <= T1"])
bad("-average 0:inf", ["-average", "0:inf"], [r"-average 0:inf", r"end 'inf' is not a finite time", r"T0 <= T1"])
bad("-time nan", ["-time", "nan"], [r"-time nan", r"'nan' is not a finite time", r"ranges T0:T1"])
bad("-time 0:inf", ["-time", "0:inf"], [r"-time 0:inf", r"range end 'inf' is not a finite time"])
bad("-time selecting nothing", ["-time", "0.3:0.5"], [r"-time 0\.3:0\.5", r"no time directory"])

# ------------------------------------------------------------------ fields
VF = r"0\.1/voidfraction"
bad("gas fraction 1.5 (ASCII)", [], [VF + FILE_POS, r"cell 17", r"gas fraction \(-field voidfraction\) 1\.5",
                                      r"\[0, 1\]"], set_field("0.1", "voidfraction", {17: 1.5}))
bad("gas fraction -0.3 (binary)", [], [VF + BIN_POS, r"cell 42", r"-0\.3", r"\[0, 1\]"],
    set_field("0.1", "voidfraction", {42: -0.3}, binary=True))
bad("gas fraction 1.5 (gzip)", [], [r"voidfraction\.gz" + FILE_POS, r"cell 3", r"\[0, 1\]"],
    set_field("0.1", "voidfraction", {3: 1.5}, gz=True))
bad("gas fraction uniform 1.5", [], [VF + FILE_POS, r"uniform gas fraction .* 1\.5", r"\[0, 1\]"],
    set_field("0.1", "voidfraction", uniform=1.5))
bad("gas fraction 1 + 1e-5 (beyond the tolerance)", [], [VF + FILE_POS, r"cell 5", r"1\.00001", r"\[0, 1\]",
                                                          r"within 1e-06"],
    set_field("0.1", "voidfraction", {5: 1 + 1e-5}))
bad("gas fraction -inf (ASCII)", [], [VF + FILE_POS, r"cell 8: non-finite value '-inf'", r"\[0, 1\]"],
    set_field("0.1", "voidfraction", {8: -np.inf}))
bad("gas fraction NaN (binary)", [], [VF + BIN_POS, r"cell 8: non-finite value 'nan'", r"\[0, 1\]"],
    set_field("0.1", "voidfraction", {8: np.nan}, binary=True))
bad("temperature inf (binary)", [], [r"0\.2/T" + BIN_POS, r"cell 12: non-finite value 'inf'", r"\(0, 10000\] K"],
    set_field("0.2", "T", {12: np.inf}, binary=True))
bad("mass fraction NaN (ASCII)", [], [r"0\.1/CH4" + FILE_POS, r"cell 1: non-finite value 'nan'", r"\[0, 1\]"],
    set_field("0.1", "CH4", {1: np.nan}))
bad("temperature passed as the gas fraction", ["-field", "T"],
    [r"0/T" + FILE_POS, r"cell 0", r"gas fraction \(-field T\) 673", r"\[0, 1\]"])
bad("settled bed's gas fraction 2", [], [r"0/voidfraction" + FILE_POS, r"cell 0", r"\[0, 1\]"],
    set_field("0", "voidfraction", {0: 2.0}))
bad("solid fraction 1.2", ["-solidField", "alpha.particles"],
    [r"0\.1/alpha\.particles" + FILE_POS, r"cell 9", r"solid fraction \(-solidField alpha\.particles\) 1\.2", r"\[0, 1\]"],
    set_field("0.1", "alpha.particles", {9: 1.2}))
bad("solid fraction -0.5 (binary)", ["-solidField", "alpha.particles"],
    [r"0\.1/alpha\.particles" + BIN_POS, r"cell 9", r"-0\.5", r"\[0, 1\]"],
    set_field("0.1", "alpha.particles", {9: -0.5}, binary=True))
for v, tag in ((-5.0, "-5"), (0.0, "0"), (1e5, "100000")):
    bad("temperature %s K" % tag, [], [r"0\.1/T" + FILE_POS, r"cell 11", r"temperature \(-T T, absolute\) " + tag,
                                        r"\(0, 10000\] K"], set_field("0.1", "T", {11: v}))
bad("temperature uniform 0 (binary file)", [], [r"0\.2/T" + FILE_POS, r"uniform temperature", r"\(0, 10000\] K"],
    set_field("0.2", "T", uniform=0.0, binary=True))
bad("pressure passed as T", ["-T", "p"], [r"0\.1/p" + FILE_POS, r"temperature \(-T p", r"\(0, 10000\] K"],
    set_field("0.1", "p", values=lambda t: np.full(n, 101325.0)))
bad("mass fraction 1.3", [], [r"0\.1/CO" + FILE_POS, r"cell 2", r"mass fraction of CO \(field CO\) 1\.3", r"\[0, 1\]"],
    set_field("0.1", "CO", {2: 1.3}))
bad("mass fraction -0.2 (binary)", [], [r"0\.2/Ar" + BIN_POS, r"cell 30", r"mass fraction of Ar", r"\[0, 1\]"],
    set_field("0.2", "Ar", {30: -0.2}, binary=True))
bad("mass fraction in percent", [], [r"0\.1/H2O" + FILE_POS, r"uniform mass fraction of H2O", r"15", r"\[0, 1\]"],
    set_field("0.1", "H2O", uniform=15.0))


def gravity(value):
    def mutate(case):
        with open(os.path.join(case, "constant", "g"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
                    "dimensions [0 1 -2 0 0 0 0];\nvalue %s;\n" % value)
    return mutate


bad("zero gravity", [], [r"constant/g", r"\|g\| = 0", r"\(0, inf\)"], gravity("(0 0 0)"))
bad("non-finite gravity", [], [r"constant/g:\d+ \(byte \d+\)", r"non-finite|a number"], gravity("(0 nan 0)"))

# ------------------------------------------------------------------ particles.h5
for qty, (i, v), rng_text in (("Re", (5, np.nan), r"Re_p nan .*\[0, inf\)"), ("Re", (6, np.inf), r"Re_p inf"),
                              ("Re", (7, -1.0), r"Re_p -1 .*\[0, inf\)"), ("Nu", (8, -2.0), r"Nu_p -2 .*\[0, inf\)"),
                              ("Nu", (9, np.nan), r"Nu_p nan"), ("q_gp", (10, np.inf), r"q_gp inf .*\(-inf, inf\)"),
                              ("q_pp", (11, np.nan), r"q_pp nan"), ("q_pgp", (12, -np.inf), r"q_pgp -inf"),
                              ("q_rad", (13, np.nan), r"q_rad nan")):
    bad("particles.h5 %s of particle %d = %s" % (qty, i, v), [],
        [r"0\.2/particles\.h5", r"particle %d \(id %d\)" % (i, i), rng_text],
        lambda case, qty=qty, i=i, v=v: particles(case, "0.2", **{qty: (i, v)}))
bad("particles.h5 cell beyond the mesh", [], [r"0\.1/particles\.h5", r"particle 4 has cell 100000", r"\[0,200\)"],
    lambda case: particles(case, "0.1", cells=(4, 100000)))

# ------------------------------------------------------------------ round-off: clipped, counted
def tolerated(name, mutate, expect_clipped, args=()):
    case = fresh(re.sub(r"[^A-Za-z0-9]+", "_", name), mutate)
    r, out = run(case, args)
    ok = r is not None and r.returncode == 0
    g = garbage(out) if ok else ["exit %s: %s" % (r and r.returncode, r and r.stderr[-300:])]
    nclip = h5_values(out)["perTime/n_clipped"] if ok else None
    said = ok and re.search(r"clipped %d value\(s\) of \S+ onto \[0, 1\]" % sum(expect_clipped), r.stderr)
    check(ok and not g and list(nclip) == list(expect_clipped) and said,
          "%s: exit 0, clean output (%s), n_clipped %s, log: %s" % (name, "; ".join(g) or "no NaN/inf, V_gas <= V_cells",
                                                                    nclip, said and said.group(0)))
    return out


d = 5e-7
out = tolerated("gas fraction within 1e-6 of [0, 1]",
                set_field("0.1", "voidfraction", {150: 1 + d, 151: 1 + d, 152: 1 + 1e-6, 0: -d, 1: -1e-7}), [0, 5, 0])
v = h5_values(out)
check(np.all(v["bubbles/eps_mean"] <= 1) and np.all(v["bubbles/V_gas"] <= v["bubbles/V_cells"]),
      "clipped: eps_mean <= 1, V_gas <= V_cells")
tolerated("binary solid fraction within 1e-6", set_field("0.2", "alpha.particles", {150: -d, 4: 1 + d}, binary=True),
          [0, 0, 2], ["-solidField", "alpha.particles"])
tolerated("mass fraction within 1e-6", set_field("0.2", "CO", {7: 1 + 1e-7}), [0, 0, 1])

print("bad inputs tried %d: named errors %d, errors without name/range %d, aborts without message %d, "
      "silent results %d, hangs %d" % (tally["tried"], tally["named"], tally["unnamed"], tally["abort"],
                                       tally["silent"], tally["hang"]))
check(tally["named"] == tally["tried"], "every bad input gives a named error (%d of %d)" % (tally["named"], tally["tried"]))
if not check.fails:
    work = os.path.dirname(base)
    for d in os.listdir(work):
        if d.startswith("ranges_"):
            shutil.rmtree(os.path.join(work, d))
check.done()
