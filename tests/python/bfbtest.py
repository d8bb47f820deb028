"""Shared helpers of BFBcoupling's Python test drivers (run by Debian's /usr/bin/python3).

    from bfbtest import check, finish, read_scalar_field, FEED_GAS, gas_properties
Each driver reports 'PASS ...'/'FAIL ...' lines and ends with the plain
'N passed, N failed' line that CI reads."""
import argparse
import collections
import ctypes
import functools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import types

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bubbles", "python"))
import bfbfoam  # noqa: E402

_passed, _failed = [0], []


def check(ok, what):
    """Records one check and prints it."""
    print(("PASS " if ok else "FAIL ") + what)
    if ok:
        _passed[0] += 1
    else:
        _failed.append(what)
    return bool(ok)


def copy_tutorial(name, dest):
    """Copies tutorials/<name> to dest without anything a run wrote (time and processor
    folders, postProcessing, logs, DEM restarts, the mesh, a 0 written from 0.orig), so that a test starts
    from the committed case whatever was run in the source tree.  Links stay links, as
    'cp -r' keeps them: a case must not depend on its place in the tree (the files the
    tutorials share, they reach through BFB_PROJECT_DIR).  Returns dest."""
    src = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", name)
    written = shutil.ignore_patterns("processor*", "[1-9]*", "0.[0-9]*", "postProcessing", "log.*",
                                     "time.*", "restart.*", "incompleteTimes", "polyMesh")

    def ignore(folder, names):
        # a 0/ beside 0.orig is written by the case's Allrun; without 0.orig it is the case's
        dropped = set(written(folder, names))
        if folder == src and "0.orig" in names:
            dropped.add("0")
        return dropped
    shutil.copytree(src, dest, symlinks=True, ignore=ignore)
    return dest


FEED_LINE = re.compile(
    r"^feed (\S+): mass flow (\S+) kg/s, psi_b p_b U_b\.S (\S+) kg/s \(area (\S+) m2, "
    r"p_b (\S+) Pa, T_b (\S+) K, psi_b (\S+) s2/m2\)", re.M)


def solver_log_lines(text):
    """Yields (t, Tmin, Tmax, line) for every line of an OpenFOAM solver log: the step's
    time ('Time = ') and the latest 'min/max(T) = ' before the line (None until seen)."""
    t = Tmin = Tmax = None
    for line in text.splitlines():
        m = re.match(r"^Time = (\S+)", line)
        if m:
            t = float(m.group(1))
        m = re.match(r"^min/max\(T\) = (\S+), (\S+)", line)
        if m:
            Tmin, Tmax = float(m.group(1)), float(m.group(2))
        yield t, Tmin, Tmax, line


def check_feed(log_text, what, velocity, area, molar_mass=None, tolerance=1e-10):
    """The solver's 'feed <patch>: ...' lines (one per patch and CFD step): the inlet mass
    flow equals rho_b U_g A at every step, with rho_b = psi_b p_b the inlet face's density
    of that step; velocity(i) gives U_g (m/s) of the i-th line (a number: constant) and
    area the patch area (m2).  With molar_mass (kg/mol) psi_b is also checked against the
    ideal gas, M/(R T_b).  Returns the number of steps checked."""
    lines = FEED_LINE.findall(log_text)
    worst, worst_gas, n = 0.0, 0.0, len(lines)
    for i, (patch, flow, _, a, p_b, T_b, psi_b) in enumerate(lines):
        U = velocity(i) if callable(velocity) else velocity
        ref = float(psi_b) * float(p_b) * U * area
        worst = max(worst, abs(float(flow) - ref) / ref if ref > 0 else float("inf"))
        if molar_mass is not None:
            worst_gas = max(worst_gas, abs(float(psi_b) * 8.314462618 * float(T_b) / molar_mass - 1))
    check(n > 0 and worst <= tolerance,
          "%s: inlet mass flow = psi_b p_b U_g A at every one of %d steps, worst relative "
          "difference %.1e (<= %.0e)" % (what, n, worst, tolerance))
    if molar_mass is not None:
        check(n > 0 and worst_gas < 1e-5,
              "%s: psi_b = M/(R T_b) of the feed (ideal gas) within %.1e" % (what, worst_gas))
    return n


_VEC = r"\(([^ ]+) ([^ ]+) ([^ )]+)\)"
COUPLING_LINE = re.compile(
    r"pressure force " + _VEC + r" N of the solids' share " + _VEC + r" N \(" + _VEC +
    r" N from cells without particles(?:, " + _VEC + r" N stranded)?\)")
MOMENTUM_LINE = re.compile(
    r"momentum exchange: particles received " + _VEC + r" N s, gas received " + _VEC + r" N s")


def check_momentum(log_text, what, tolerance=1e-12):
    """The coupling's per-step log: the pressure-gradient forces the particles received add
    up to the solids' share of -grad(p) over the cells (less what was stranded in cells
    without particles or particle neighbours), and the gas received minus the particles'
    drag impulse at the velocity they saw, both to round-off relative to their size.
    Returns the number of steps checked."""
    vec = lambda g, k: np.array([float(v) for v in g[k:k + 3]]) if g[k] is not None else np.zeros(3)
    worst_f, worst_j, n = 0.0, 0.0, 0
    for m in COUPLING_LINE.finditer(log_text):
        g = m.groups()
        fp, share, stranded = vec(g, 0), vec(g, 3), vec(g, 9)
        scale = max(np.abs(share).max(), 1e-300)
        worst_f = max(worst_f, np.abs(fp - (share - stranded)).max() / scale)
        n += 1
    impulses = MOMENTUM_LINE.findall(log_text)
    for g in impulses:
        J, gas = vec(g, 0), vec(g, 3)
        scale = np.abs(J).max()
        if scale > 0:
            worst_j = max(worst_j, np.abs(J + gas).max() / scale)
    check(n > 0 and worst_f <= tolerance,
          "%s: the particles' pressure forces add up to the solids' share of -grad(p) at every one "
          "of %d steps (worst relative difference %.1e <= %.0e)" % (what, n, worst_f, tolerance))
    check(len(impulses) > 0 and worst_j <= tolerance,
          "%s: the gas received minus the particles' drag impulse at every step (worst relative "
          "difference %.1e <= %.0e)" % (what, worst_j, tolerance))
    return n


def finish():
    """Prints the closing line and exits non-zero if any check failed."""
    print("%d passed, %d failed" % (_passed[0], len(_failed)))
    sys.exit(1 if _failed else 0)


def run_check_from_command_line(checks, prefix):
    """The LIGGGHTS test drivers' command line: '<check> --launcher PATH [--liggghts PATH]
    [--workdir DIR]'; runs checks[check](args) in the work folder, then finish()."""
    ap = argparse.ArgumentParser()
    ap.add_argument("check", choices=sorted(checks))
    ap.add_argument("--launcher", required=True)
    ap.add_argument("--liggghts", default="/usr/bin/liggghts")
    ap.add_argument("--workdir", default=None)
    a = ap.parse_args()
    a.workdir = a.workdir or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(a.workdir, exist_ok=True)
    checks[a.check](a)
    finish()


def run_liggghts(launcher, infile, workdir, variables=None, np_ranks=1, expect_ok=True, timeout=900):
    """Runs liggghtsBFB (or liggghts) on infile in workdir with '-var NAME VALUE' for each
    variable, under mpirun when np_ranks > 1 (as root: Open MPI's allow-root variables);
    log in workdir/log.liggghts.  A failing run stops the test unless expect_ok is False.
    Returns the CompletedProcess (stdout and stderr together, as text)."""
    cmd = [launcher, "-in", infile, "-log", "log.liggghts"]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    if np_ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np_ranks)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    p = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace", env=env, timeout=timeout)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-3000:])
        raise SystemExit("FAIL: %s exited with %d" % (" ".join(cmd), p.returncode))
    return p


def read_scalar_field(path, n_cells=None):
    """internalField of an OpenFOAM volScalarField (ASCII or binary, uniform or not), as
    an array: bfbfoam, the reader bfbBubbles uses (n_cells: the mesh's, read from the
    case when not given)."""
    return bfbfoam.read_field_file(path, n_cells)


FEED_X = "CO=0.2,H2=0.6,Ar=0.2"   # the paper's feed, by mole (Table 2)


def gas_properties(T_K, p_Pa=101325.0, X=FEED_X):
    """The gas of constant properties that a case's ./Allrun writes into constant/gasProperties
    with 'bfbChem transport -T T_K -p p_Pa -X X --foam', here from the same command's --json
    (libbfbchem, so nothing is typed by hand): a namespace with T (K), p (Pa), M (kg/mol),
    rho (kg/m3, ideal gas), cp (J/(kg K)), mu (Pa s), kappa (W/(m K)) and Pr = mu cp/kappa."""
    out = subprocess.run(["bfbChem", "transport", "-T", repr(float(T_K)), "-p", repr(float(p_Pa)), "-X", X,
                          "--json"], stdout=subprocess.PIPE, universal_newlines=True, check=True)
    d = json.loads(out.stdout)
    return types.SimpleNamespace(T=d["T_K"], p=d["p_Pa"], M=d["M_kg_mol"], rho=d["rho_kg_m3"],
                                 cp=d["cp_J_kgK"], mu=d["mu_Pa_s"], kappa=d["kappa_W_mK"], Pr=d["Pr"])


class _GasOnFirstUse:
    """gas_properties(*args), run on the first attribute read (bfbChem is on the PATH once
    etc/bashrc is sourced; drivers that do not use the gas never call it)."""

    def __init__(self, *args):
        self._args, self._gas = args, None

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if self._gas is None:
            self._gas = gas_properties(*self._args)
        return getattr(self._gas, name)


# The verification cases' gas: the paper's feed at 673 K and 1 atm as one ideal gas
# (constant/gasProperties of those cases).
FEED_GAS = _GasOnFirstUse(673.0, 101325.0, FEED_X)


class _DragResult(ctypes.Structure):
    """bfb_drag_result of bfbDrag.h."""
    _fields_ = [("beta", ctypes.c_double), ("K", ctypes.c_double), ("Re_p", ctypes.c_double)]


@functools.lru_cache(maxsize=None)
def _drag_law(model):
    """libbfbcouplingkernels.so of the build (the library the solver links) and the enum
    value of the drag model's name."""
    lib = ctypes.CDLL(os.path.join(os.environ["BFB_BUILD_DIR"], "lib", "libbfbcouplingkernels.so"))
    lib.bfb_drag.argtypes = [ctypes.c_int] + [ctypes.c_double] * 5 + [ctypes.POINTER(_DragResult)]
    m = ctypes.c_int()
    err = ctypes.create_string_buffer(256)
    if lib.bfb_drag_model_from_name(model.encode(), ctypes.byref(m), err, ctypes.c_size_t(len(err))) != 0:
        raise ValueError(err.value.decode())
    return lib, m.value


def drag_K(model, eps_g, rho_g, mu_g, d_p, slip):
    """K (kg/s, force per unit slip on one particle) of the drag law 'model' (Gidaspow,
    WenYu, ...: couplingProperties' drag), from foamCoupling/kernels' bfb_drag itself, the
    function the solver calls, through ctypes."""
    lib, m = _drag_law(model)
    r = _DragResult()
    if lib.bfb_drag(m, eps_g, rho_g, mu_g, d_p, slip, ctypes.byref(r)) != 0:
        raise ValueError("bfb_drag(%s, %r): invalid input" % (model, (eps_g, rho_g, mu_g, d_p, slip)))
    return r.K


class CATALYST:
    """The paper's particle (Table 2)."""
    d = 1.25e-4                   # m
    rho = 1680.0                  # kg/m3
    volume = math.pi / 6 * d**3   # m3
    mass = rho * volume           # kg


def ergun_gradient(U, eps, d=CATALYST.d, mu=None, rho=None):
    """Ergun (1952): pressure gradient (Pa/m) of a packed bed at superficial velocity U
    (gas: FEED_GAS unless given)."""
    mu = FEED_GAS.mu if mu is None else mu
    rho = FEED_GAS.rho if rho is None else rho
    return 150 * mu * U * (1 - eps) ** 2 / (eps**3 * d**2) + 1.75 * rho * U**2 * (1 - eps) / (eps**3 * d)


def gunn_cbrt_pr(nu, re_p, eps):
    """Pr^(1/3) that makes Gunn's Nu(eps, Re, Pr) equal nu (bfbHeatTransfer.h)."""
    a = 7 - 10 * eps + 5 * eps**2
    b = 1.33 - 2.4 * eps + 1.2 * eps**2
    return (nu - a) / (0.7 * a * re_p**0.2 + b * re_p**0.7)


def ranz_marshall_cbrt_pr(nu, re_p, eps):
    """Pr^(1/3) that makes Ranz-Marshall's Nu(Re, Pr) equal nu."""
    return (nu - 2) / (0.6 * np.sqrt(re_p))


def one_prandtl_per_cell(P, cbrt_pr):
    """Pr is a gas property, one per cell: inverting the Nusselt correlation (cbrt_pr)
    for each moving particle of a particles.h5 (P: dict of its datasets) must give one
    Pr per cell.  Re_p and Nu_p in the file are those of the last coupling step's
    start, gas_fraction and cell those of its end (foamCoupling/README.md), so a particle
    whose cell or eps_g changed in that step may stray: the check is statistical.
    Returns the fraction of the particles (in cells with >= 3 of Re_p spread > 10%)
    whose implied Pr lies within 1% of their cell's median, their count, and the
    implied Pr's 5th and 95th percentiles over them."""
    moving = P["Re_p"] > 1e-3
    pr = cbrt_pr(P["Nu_p"], P["Re_p"], P["gas_fraction"])**3
    by_cell = collections.defaultdict(list)
    for i in np.nonzero(moving)[0]:
        by_cell[P["cell"][i]].append(i)
    agree = total = 0
    kept = []
    for idx in by_cell.values():
        re_p = P["Re_p"][idx]
        if len(idx) < 3 or re_p.max() < 1.1 * re_p.min():
            continue
        med = np.median(pr[idx])
        total += len(idx)
        agree += int(np.sum(np.abs(pr[idx] - med) <= 0.01 * abs(med)))
        kept.extend(idx)
    q = np.percentile(pr[kept], [5, 95]) if kept else (np.nan, np.nan)
    return (agree / total if total else 0.0), total, q
