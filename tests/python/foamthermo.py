"""The OpenFOAM thermo of the methanation gas, as the tests read it: constant/thermo
written by chemkinToFoam from chemistry/data (bin/bfbFoamThermo), NASA-7 (janaf)
polynomials per specie, evaluated as OpenFOAM does."""
import os
import re

SPECIES = ["CO", "H2", "CH4", "H2O", "CO2", "AR"]          # libbfbchem's order
ATOMS = {"CO": (1, 0, 1, 0), "H2": (0, 2, 0, 0), "CH4": (1, 4, 0, 0),   # C H O Ar
         "H2O": (0, 2, 1, 0), "CO2": (1, 0, 2, 0), "AR": (0, 0, 0, 1)}
FEED_X = {"CO": 0.2, "H2": 0.6, "AR": 0.2}                # the paper's feed, by mole
T_STD = 298.15          # K, OpenFOAM's Tstd (formation enthalpy reference)
# OpenFOAM's RR = 1e3 N_A k_B with its N_A (fundamentalConstants.C) and k_B
# (etc/controlDict), J/(kmol K)
R_FOAM = 1e3 * 6.0221417930e+23 * 1.38065e-23


def read_thermo(constant):
    """{specie: (W kg/kmol, Tcommon, high coeffs, low coeffs)} from constant/thermo
    (species absent from the file are left out)."""
    text = open(os.path.join(constant, "thermo")).read()
    out = {}
    num = r"([-+.eE0-9]+)"
    for sp in SPECIES:
        m = re.search(r"^%s\s*\{(.*?)^\}" % sp, text, re.S | re.M)
        if m is None:
            continue
        body = m.group(1)
        W = float(re.search(r"molWeight\s+" + num, body).group(1))
        Tc = float(re.search(r"Tcommon\s+" + num, body).group(1))
        hi = [float(x) for x in re.search(r"highCpCoeffs\s*\(([^)]*)\)", body).group(1).split()]
        lo = [float(x) for x in re.search(r"lowCpCoeffs\s*\(([^)]*)\)", body).group(1).split()]
        out[sp] = (W, Tc, hi, lo)
    return out


def molar_masses(constant):
    """{specie: W, kg/mol} from constant/thermo."""
    return {sp: v[0] * 1e-3 for sp, v in read_thermo(constant).items()}


def _h(a, T, W):
    return R_FOAM / W * (((((a[4] / 5 * T + a[3] / 4) * T + a[2] / 3) * T + a[1] / 2) * T + a[0]) * T + a[5])


def ha(thermo, sp, T):
    """Absolute enthalpy (formation included) of sp, J/kg, as OpenFOAM's janaf."""
    W, Tc, hi, lo = thermo[sp]
    return _h(hi if T >= Tc else lo, T, W)


def hc(thermo, sp):
    """OpenFOAM's Hc: the (low-range) enthalpy at Tstd, J/kg."""
    W, Tc, hi, lo = thermo[sp]
    return _h(lo, T_STD, W)


def cp(thermo, sp, T):
    """Specific heat of sp, J/(kg K)."""
    W, Tc, hi, lo = thermo[sp]
    a = hi if T >= Tc else lo
    return R_FOAM / W * ((((a[4] * T + a[3]) * T + a[2]) * T + a[1]) * T + a[0])


def feed_Y(thermo):
    """Mass fractions of the paper's feed with OpenFOAM's molar masses."""
    m = sum(FEED_X.get(s, 0.0) * thermo[s][0] for s in thermo)
    return {s: FEED_X.get(s, 0.0) * thermo[s][0] / m for s in thermo}
