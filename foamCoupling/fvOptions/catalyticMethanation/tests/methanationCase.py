"""Writing and reading the small reactingFoam cases of the catalyticMethanation tests.

The gas thermo comes from chemistry/data through chemkinToFoam, as in
chemistry/tests/test_chemkinToFoam.sh: bfbChem writes the Sutherland transport
dictionary, chemkinToFoam converts chem.inp + therm.dat.  Combustion model none: only
the fvOption reacts."""
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["BFB_PROJECT_DIR"], "tests", "python"))
from bfbtest import read_scalar_field  # noqa: E402,F401

DATA = os.path.join(os.environ["BFB_PROJECT_DIR"], "chemistry", "data")
from foamthermo import ATOMS, FEED_X, R_FOAM as R_UNIVERSAL, SPECIES, T_STD  # noqa: E402,F401
from foamthermo import feed_Y, ha, hc, read_thermo  # noqa: E402,F401


def header(cls, obj):
    return ("FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj))


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def sh(cmd, cwd, log=None, expect_ok=True, timeout=600):
    """Runs cmd (a list) in cwd; output to cwd/log.<name>.  Stops the test if it fails
    and expect_ok.  Returns (returncode, output)."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace", timeout=timeout, env=env)
    name = cmd[0] if cmd[0] != "mpirun" else cmd[-2]
    with open(os.path.join(cwd, log or "log." + os.path.basename(name)), "w") as f:
        f.write(p.stdout)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-4000:])
        raise SystemExit("FAIL: '%s' exited with %d" % (" ".join(cmd), p.returncode))
    return p.returncode, p.stdout


def make_thermo(constant, chem_inp=None):
    """constant/thermo and constant/reactions from the shipped CHEMKIN files (or another
    species list chem_inp with the shipped therm.dat), by bin/bfbFoamThermo."""
    os.makedirs(constant, exist_ok=True)
    sh(["bfbFoamThermo"] + (["-chem", chem_inp] if chem_inp else []) + [os.path.abspath(constant)], constant,
       "log.bfbFoamThermo")


def thermophysical_properties():
    # dpdt off: the tests check the source's own energy balance (closed box: total
    # enthalpy; the thermostat keeps T), not the compression work of a closed box
    return header("dictionary", "thermophysicalProperties") + """
thermoType
{
    type            hePsiThermo;
    mixture         reactingMixture;
    transport       sutherland;
    thermo          janaf;
    energy          sensibleEnthalpy;
    equationOfState perfectGas;
    specie          specie;
}
inertSpecie     AR;
dpdt            no;
chemistryReader foamChemistryReader;
foamChemistryFile "<constant>/reactions";
foamChemistryThermoFile "<constant>/thermo";
"""


def common_constant(constant, chem_inp=None):
    make_thermo(constant, chem_inp)
    write(os.path.join(constant, "thermophysicalProperties"), thermophysical_properties())
    write(os.path.join(constant, "combustionProperties"),
          header("dictionary", "combustionProperties") + "combustionModel none;\nactive false;\n")
    write(os.path.join(constant, "chemistryProperties"),
          header("dictionary", "chemistryProperties")
          + "chemistryType { solver none; }\nchemistry off;\ninitialChemicalTimeStep 1e-7;\n")
    write(os.path.join(constant, "turbulenceProperties"),
          header("dictionary", "turbulenceProperties") + "simulationType laminar;\n")


def fv_options(extra=""):
    return header("dictionary", "fvOptions") + """
catalyst
{
    type            catalyticMethanation;
    selectionMode   all;
    particleDensity 1680;
%s
}
""" % extra


def scalar_field(name, internal, boundary, dims="[0 0 0 0 0 0 0]"):
    if isinstance(internal, (list, tuple, np.ndarray)):
        internal = "nonuniform List<scalar> %d (%s)" % (len(internal), " ".join("%.17g" % v for v in internal))
    else:
        internal = "uniform %.17g" % internal
    return (header("volScalarField", name) + "dimensions %s;\ninternalField %s;\nboundaryField\n{\n%s\n}\n"
            % (dims, internal, boundary))


def time_dirs(case):
    return sorted((d for d in os.listdir(case) if re.match(r"^[-+.eE0-9]+$", d)), key=float)


def read_fields(case, time, n_cells, names):
    return {n: read_scalar_field(os.path.join(case, time, n), n_cells) for n in names}


def element_moles(thermo, Y):
    """Moles of C, H, O, Ar per kg of gas (arrays over cells), OpenFOAM's W (kg/kmol)."""
    E = np.zeros((4, len(Y["CO"])))
    for s in SPECIES:
        for k in range(4):
            E[k] += ATOMS[s][k] * Y[s] / thermo[s][0]
    return E
