"""Species and gas of a case as its thermo names them, on a constructed methanation
case (chemkinToFoam's layout: constant/thermophysicalProperties names constant/reactions,
whose species list spells argon AR): every species' bubble mean is finite, Ar included;
the gas of the correlations comes from -T0/-feed through libbfbchem, and the output
states the A and D_t of the quasi-2-D bed and how the Horio-Nonaka curve reads there."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "physics", "python"))
import bfbphysics  # noqa: E402
import foamcase as fc  # noqa: E402

check = fc.Checker()
DX = 0.5e-3
m = fc.hex_mesh(np.linspace(0, 0.005, 11), np.linspace(0, 0.03, 61), [0, DX])
ctr, vol = m.geometry()
eps = np.where(ctr[:, 1] < 0.006, 0.45, 1.0)
disc = (ctr[:, 0] - 0.0025) ** 2 + (ctr[:, 1] - 0.003) ** 2 < 0.0015 ** 2
eps[disc] = 0.95
FIELDS = {"CO": 0.1, "H2": 0.05, "CH4": 0.2, "H2O": 0.15, "CO2": 0.05, "AR": 0.45}


def write_case(name, thermo=True, species_fields=FIELDS):
    case = fc.workdir(name)
    fc.write_mesh(case, m)
    fc.write_field(case, 0.02, "voidfraction", eps, m)
    for s, y in species_fields.items():
        fc.write_field(case, 0.02, s, y * (1 + 0.1 * ctr[:, 0] / 0.005), m)
    if thermo:
        with open(os.path.join(case, "constant", "thermophysicalProperties"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
                    "thermoType { type hePsiThermo; mixture reactingMixture; transport sutherland; }\n"
                    "inertSpecie AR;\nchemistryReader foamChemistryReader;\n"
                    "foamChemistryFile \"<constant>/reactions\";\nfoamChemistryThermoFile \"<constant>/thermo\";\n")
        with open(os.path.join(case, "constant", "reactions"), "w") as f:
            f.write("elements 4(C H O Ar);\n\nspecies 6(CO H2 CH4 H2O CO2 AR);\n\nreactions\n{\n}\n")
    return case


# --- species: the default list CO,H2,CH4,H2O,CO2,Ar against the thermo's (AR) ---------
case = write_case("species_thermo")
fc.run(["-case", case, "-quiet"])
res = fc.load(case)
B = res["bubbles"]
check(len(B["d_b"]) == 1, "one bubble")
w = vol[disc] * eps[disc]
for s in ("CO", "H2", "CH4", "H2O", "CO2", "Ar"):
    y = B["Y_%s" % s]
    field = FIELDS[s.upper()] * (1 + 0.1 * ctr[disc, 0] / 0.005)
    check(np.all(np.isfinite(y)) and abs(y[0] - (w * field).sum() / w.sum()) < 1e-12,
          "Y_%s finite, the gas-volume-weighted mean of its field (%.6g)" % (s, y[0]))
import h5py  # noqa: E402
with h5py.File(os.path.join(case, "postProcessing", "bubbles", "bubbles.h5"), "r") as f:
    fld = f["bubbles/Y_Ar"].attrs["field"]
    src = f.attrs["species_source"]
fld = fld.decode() if isinstance(fld, bytes) else str(fld)
src = src.decode() if isinstance(src, bytes) else str(src)
check(fld == "AR" and "constant/reactions" in src, "Y_Ar read from the field AR (%s; %s)" % (fld, src))
bad = fc.run(["-case", case, "-quiet", "-species", "CO,N2"], expect_ok=False)
check(bad.returncode != 0 and "-species N2: not a species of the case's thermo" in bad.stderr and "AR" in bad.stderr,
      "a -species name the thermo does not list is an error naming the list")
r = fc.run(["-case", case, "-quiet", "-species", "ar,co"])
B = fc.load(case)["bubbles"]
check("Y_ar" in B and np.isfinite(B["Y_ar"][0]) and np.isfinite(B["Y_co"][0]), "-species ar,co: any case")

# the thermo lists a species the default list does not know, and lacks one it has
case2 = write_case("species_subset", species_fields={"CO": 0.5, "AR": 0.5})
with open(os.path.join(case2, "constant", "reactions"), "w") as f:
    f.write("species 3(CO AR N2);\n")
r = fc.run(["-case", case2, "-quiet"])
B = fc.load(case2)["bubbles"]
check(sorted(k for k in B if k.startswith("Y_")) == ["Y_Ar", "Y_CO"] and "skipped: H2 CH4 H2O CO2" in r.stderr,
      "default species the thermo lacks are skipped with a note (%s)" % sorted(k for k in B if k.startswith("Y_")))

# no thermo list: the field files are matched ignoring case
case3 = write_case("species_nolist", thermo=False, species_fields={"CO": 0.5, "ar": 0.5})
fc.run(["-case", case3, "-quiet"])
B = fc.load(case3)["bubbles"]
check(np.isfinite(B["Y_Ar"][0]) and np.isfinite(B["Y_CO"][0]) and np.all(np.isnan(B["Y_CH4"])),
      "no thermo list: Ar finds the file 'ar'; absent species stay NaN")

# a single gas (thermophysicalProperties without a species list): no species columns
case4 = write_case("species_single", thermo=False, species_fields={})
with open(os.path.join(case4, "constant", "thermophysicalProperties"), "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
            "thermoType { type hePsiThermo; mixture pureMixture; }\nmixture { specie { molWeight 14.8012; } }\n")
r = fc.run(["-case", case4, "-quiet"])
B = fc.load(case4)["bubbles"]
check(not [k for k in B if k.startswith("Y_")] and "skipped: CO H2 CH4 H2O CO2 Ar" in r.stderr,
      "single gas: no Y_ columns (no NaN ones), a note says so")

# --- gas of the correlations from the case's T0 and feed (libbfbchem) -------------------
U, DP, RHOP, T0 = 0.165, 1.25e-4, 1680.0, 673.0
r = fc.run(["-case", case, "-quiet", "-U", str(U), "-dp", str(DP), "-rhop", str(RHOP),
            "-T0", str(T0), "-feed", "CO=0.2,H2=0.6,Ar=0.2"])
res = fc.load(case)
with h5py.File(os.path.join(case, "postProcessing", "bubbles", "bubbles.h5"), "r") as f:
    pa = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f["profiles"].attrs.items()}
M = 0.2 * 28.0101 + 0.6 * 2.01588 + 0.2 * 39.948          # g/mol
rho = 101325 * M * 1e-3 / (8.314462618 * T0)
check(abs(pa["rho_g"] - rho) < 1e-4 * rho and "libbfbchem" in pa["rho_g_source"] and "T0 673 K" in pa["rho_g_source"],
      "rho_g %.6g kg/m3 = p M / (R T0) %.6g, from libbfbchem" % (pa["rho_g"], rho))
check(3.0e-5 < pa["mu_g"] < 3.3e-5 and "Chapman-Enskog" in pa["mu_g_source"], "mu_g %.5g Pa s (Chapman-Enskog)" % pa["mu_g"])
check("rho_g = %.6g kg/m3 (libbfbchem" % pa["rho_g"] in r.stderr and "mu_g = %.6g Pa s (libbfbchem" % pa["mu_g"] in r.stderr,
      "rho_g and mu_g printed")
g = 9.81
umf = bfbphysics.umf_wenyu(DP, pa["rho_g"], RHOP, pa["mu_g"], g)
check(abs(pa["U_mf"] - umf) < 1e-12 and pa["U_mf_source"] == "Wen-Yu", "U_mf %.5g m/s: Wen-Yu with that gas" % pa["U_mf"])
A = 0.005 * DX
check(abs(pa["area"] - A) < 1e-15 and "width 0.005 m x depth 0.0005 m" in pa["area_source"]
      and abs(pa["D_t"] - np.sqrt(4 * A / np.pi)) < 1e-15 and "circle of area A" in pa["D_t_source"],
      "A %.4g m2 (%s), D_t %.4g m (%s)" % (pa["area"], pa["area_source"], pa["D_t"], pa["D_t_source"]))
check("A = %.6g m2 (mesh volume / mesh height" % A in r.stderr and "D_t = " in r.stderr, "A and D_t stated in the log")
check(pa["D_b0_HorioNonaka"] > pa["D_bM_HorioNonaka"] and "exceeds D_bM" in pa["HorioNonaka_note"]
      and "Horio-Nonaka: the porous plate's D_b0" in r.stderr,
      "D_b0 %.4g m > D_bM %.4g m stated: %s" % (pa["D_b0_HorioNonaka"], pa["D_bM_HorioNonaka"], pa["HorioNonaka_note"]))
hn = res["profiles"]["d_b_HorioNonaka"]
check(np.all(np.diff(hn) < 0), "the Horio-Nonaka d_b falls with height here (%.4g .. %.4g m)" % (hn[0], hn[-1]))
r = fc.run(["-case", case, "-quiet", "-U", str(U), "-dp", str(DP), "-rhop", str(RHOP),
            "-T0", str(T0), "-feed", "CO=0.2,H2=0.6,Ar=0.2", "-mug", "3e-5"])
with h5py.File(os.path.join(case, "postProcessing", "bubbles", "bubbles.h5"), "r") as f:
    check(f["profiles"].attrs["mu_g"] == 3e-5 and abs(f["profiles"].attrs["rho_g"] - rho) < 1e-4 * rho,
          "-mug overrides libbfbchem's viscosity, the density stays")
bad = fc.run(["-case", case, "-quiet", "-T0", "673", "-feed", "CO=0.2,H2=0.6,Xe=0.2"], expect_ok=False)
check(bad.returncode != 0 and "unknown species 'Xe'" in bad.stderr, "unknown feed species: %s" % bad.stderr.strip())
check.done()
