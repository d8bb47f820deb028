#!/usr/bin/python3
"""An OpenFOAM library of ours (libbfbFunctionObjects.so, built by wmake) loaded into
Debian's standard postProcess through 'libs' in controlDict, on a tiny column case:
serial, and decomposed on 2 ranks.  The bed height has a closed form here: the section
mean is 0.45 below layer L and 1 above, so the 0.8 crossing, interpolated between the
centres of the two 1 mm sections, lies at (L - 0.5 + (0.8-0.45)/(1-0.45)) mm; H0 is the
height at the first time evaluated (time 0) and deltaH the rise over it.  Then a slug (a
gas layer across the column under a lifted bed): 'surface first' stops in the slug,
'surface top' finds the surface of the lifted particles, and both columns are written
whichever rule 'surface' selects.  Without nBins there is one section per cell row: on a
column of 30 rows the crossing lies between row centres, (L - 0.5 + 0.35/0.55) x 2/3 mm."""
import os
import shutil
import subprocess
import sys
import tempfile

CASE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bedColumn")
NX, NY = 2, 20
passed, failed = 0, 0


def check(ok, what):
    global passed, failed
    print(("PASS " if ok else "FAIL ") + what)
    passed += ok
    failed += not ok


def sh(cmd, cwd):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run(cmd, cwd=cwd, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace", env=env)
    with open(os.path.join(cwd, "log." + cmd.split()[0 if cmd.split()[0] != "mpirun" else 3]), "w") as f:
        f.write(p.stdout)
    if p.returncode != 0:
        print(p.stdout[-4000:])
        raise SystemExit("FAIL: '%s' exited with %d" % (cmd, p.returncode))
    return p.stdout


def write_field(case, time, layers, slug=None, ny=NY, name="voidfraction"):
    """eps 0.45 below 'layers' rows and 1 above; slug = (lo, hi): eps 0.95 there"""
    os.makedirs(os.path.join(case, time), exist_ok=True)
    values = [0.95 if slug and slug[0] <= j < slug[1] else (0.45 if j < layers else 1.0)
              for j in range(ny) for i in range(NX)]
    with open(os.path.join(case, time, name), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class volScalarField; object %s; }\n"
                "dimensions [0 0 0 0 0 0 0];\n"
                "internalField nonuniform List<scalar> %d (%s);\n"
                "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; }"
                " walls { type zeroGradient; } frontAndBack { type empty; } }\n"
                % (name, len(values), " ".join(map(str, values))))


def solver_case(work):
    """The column under Debian's scalarTransportFoam: the bed's profile as the field T,
    diffusing (DT 1e-5 m2/s, 10 ms steps) so that it moves from the first step on."""
    case = os.path.join(work, "solver")
    shutil.copytree(CASE, case)
    write_field(case, "0", 10, name="T")
    with open(os.path.join(case, "0", "U"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
                "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
                "boundaryField { inlet { type fixedValue; value uniform (0 0 0); } outlet { type fixedValue;"
                " value uniform (0 0 0); } walls { type fixedValue; value uniform (0 0 0); }"
                " frontAndBack { type empty; } }\n")
    os.makedirs(os.path.join(case, "constant"), exist_ok=True)
    with open(os.path.join(case, "constant", "transportProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
                "DT 1e-5;\n")
    with open(os.path.join(case, "system", "fvSchemes"), "a") as f:
        f.write("divSchemes { default none; div(phi,T) Gauss linear; }\n")
    with open(os.path.join(case, "system", "fvSolution"), "a") as f:
        f.write("solvers { T { solver PBiCGStab; preconditioner DILU; tolerance 1e-14; relTol 0; } }\n"
                "SIMPLE { nNonOrthogonalCorrectors 0; }\n")
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    text = text.replace("application     postProcess;", "application     scalarTransportFoam;")
    text = text.replace("endTime         1;", "endTime         0.02;").replace("deltaT          1;", "deltaT          0.01;")
    text = text.replace("startFrom       startTime;", "startFrom       latestTime;")
    open(cd, "w").write(text.replace("field           voidfraction;", "field           T;"))
    return case


def header_value(case, key):
    for root, _, files in os.walk(os.path.join(case, "postProcessing", "bed")):
        if "bedStatistics.dat" in files:
            for line in open(os.path.join(root, "bedStatistics.dat")):
                if line.startswith("# %s" % key):
                    return line.split(":", 1)[1].strip()
    return None


def read_output(case):
    rows = []
    for root, _, files in os.walk(os.path.join(case, "postProcessing", "bed")):
        if "bedStatistics.dat" in files:
            for line in open(os.path.join(root, "bedStatistics.dat")):
                if not line.startswith("#"):
                    rows.append([float(x) for x in line.split()])
    return sorted(rows)


def main():
    work = tempfile.mkdtemp(prefix="bfb_bedStatistics_")
    case = os.path.join(work, "bedColumn")
    shutil.copytree(CASE, case)
    layers = {"0": 10, "1": 14}
    for t, L in layers.items():
        write_field(case, t, L)
    sh("blockMesh", case)
    out = sh("postProcess", case)
    check("bedStatistics bed: bed height" in out, "postProcess loaded libbfbFunctionObjects.so and ran bedStatistics")
    rows = read_output(case)
    check(len(rows) == 2, "one output row per time")
    h0 = (layers["0"] - 0.5 + (0.8 - 0.45) / (1 - 0.45)) * 1e-3
    for row in rows:
        L = layers["%g" % row[0]]
        expected = (L - 0.5 + (0.8 - 0.45) / (1 - 0.45)) * 1e-3
        mean = (0.45 * L + (NY - L)) / NY
        check(abs(row[4] - expected) < 1e-9, "t=%g: bed height %.6e m, expected %.6e m" % (row[0], row[4], expected))
        check(abs(row[3] - mean) < 1e-12 and row[1] == 0.45 and row[2] == 1.0, "t=%g: min/mean/max" % row[0])
        check(len(row) == 9 and abs(row[5] - expected) < 1e-9 and abs(row[6] - expected) < 1e-9,
              "t=%g: bedHeightFirst and bedHeightTop written (equal without a slug)" % row[0])
        check(len(row) == 9 and abs(row[7] - h0) < 1e-9 and abs(row[8] - (expected - h0)) < 1e-9,
              "t=%g: H0 %.6e m (time 0), deltaH %.6e m" % (row[0], row[7] if len(row) > 7 else float("nan"),
                                                          row[8] if len(row) > 8 else float("nan")))

    # The same on two ranks: the per-section sums are reduced over processors.
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n")
    shutil.rmtree(os.path.join(case, "postProcessing"))
    sh("decomposePar -force -time 0:", case)
    sh("mpirun --oversubscribe -np 2 postProcess -parallel", case)
    rows_par = read_output(case)
    check(rows_par == rows, "2 ranks give the serial result exactly: %s" % rows_par)

    # A slug: dense 0-2 mm, gas 2-5 mm, lifted bed 5-12 mm, freeboard above.
    cd = os.path.join(case, "system", "controlDict")
    original = open(cd).read()
    slug = os.path.join(work, "slug")
    shutil.copytree(case, slug, ignore=shutil.ignore_patterns("processor*", "postProcessing", "1"))
    write_field(slug, "0", 12, slug=(2, 5))
    first = (1.5 + (0.8 - 0.45) / (0.95 - 0.45)) * 1e-3
    top = (11.5 + (0.8 - 0.45) / (1 - 0.45)) * 1e-3
    for rule, expected in [("first", first), ("top", top)]:
        open(os.path.join(slug, "system", "controlDict"), "w").write(
            original.replace("threshold       0.8;", "threshold       0.8;\n        surface %s;" % rule))
        shutil.rmtree(os.path.join(slug, "postProcessing"), ignore_errors=True)
        shutil.rmtree(os.path.join(slug, "0", "uniform"), ignore_errors=True)
        sh("postProcess -time 0", slug)
        row = read_output(slug)[0]
        check(abs(row[4] - expected) < 1e-9, "slug, surface %s: bed height %.6e m, expected %.6e m" % (rule, row[4], expected))
        check(len(row) == 9 and abs(row[5] - first) < 1e-9 and abs(row[6] - top) < 1e-9,
              "slug, surface %s: both rules written, first %.6e m, top %.6e m" % (rule, first, top))
        check(len(row) == 9 and abs(row[7] - expected) < 1e-9 and row[8] == 0,
              "slug, surface %s: H0 by the same rule (the only time), deltaH 0" % rule)
    open(os.path.join(slug, "system", "controlDict"), "w").write(
        original.replace("threshold       0.8;", "threshold       0.8;\n        surface highest;"))
    p = subprocess.run("postProcess -time 0", cwd=slug, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace")
    check(p.returncode != 0 and "surface highest is not a bed surface rule; allowed: first, top" in p.stdout
          and "controlDict" in p.stdout, "surface highest is a fatal error naming the file and the allowed values")

    # No nBins: one section per cell row, here 30 rows of 2/3 mm (100 sections of 0.2 mm
    # would interpolate between section centres that are not the row centres).
    rows30 = os.path.join(work, "rows30")
    shutil.copytree(CASE, rows30)
    for name, old, new in (("blockMeshDict", "(2 20 1)", "(2 30 1)"), ("controlDict", "nBins           20;", "")):
        path = os.path.join(rows30, "system", name)
        text = open(path).read()
        open(path, "w").write(text.replace(old, new))
    write_field(rows30, "0", 12, ny=30)
    sh("blockMesh", rows30)
    sh("postProcess -time 0", rows30)
    h = read_output(rows30)[0][4]
    expected = (12 - 0.5 + (0.8 - 0.45) / (1 - 0.45)) * 2e-3 / 3
    check(header_value(rows30, "nBins") == "30", "no nBins: %s sections (the 30 cell rows)" % header_value(rows30, "nBins"))
    check(abs(h - expected) < 1e-9, "no nBins: bed height %.6e m, expected %.6e m (crossing between row centres)"
          % (h, expected))

    # In a solver, H0 is the field as the run starts (not after the first step), and a
    # restart keeps it (the function object's state in <time>/uniform/functionObjects).
    solver = solver_case(work)
    sh("blockMesh", solver)
    out = sh("scalarTransportFoam", solver)
    rows = read_output(solver)
    check("from T at the start, time 0" in out, "scalarTransportFoam: H0 from T at the start, time 0")
    check(len(rows) == 2 and all(abs(r[7] - h0) < 1e-9 for r in rows) and abs(rows[0][4] - h0) > 1e-6,
          "scalarTransportFoam: H0 %.6e m, the initial bed's; the first step's bed height %.6e m differs"
          % (rows[0][7] if rows else float("nan"), rows[0][4] if rows else float("nan")))
    text = open(os.path.join(solver, "system", "controlDict")).read()
    open(os.path.join(solver, "system", "controlDict"), "w").write(text.replace("endTime         0.02;", "endTime         0.03;"))
    out = sh("scalarTransportFoam", solver)
    rows = read_output(solver)
    check("from the state of the run" in out and len(rows) == 3 and abs(rows[-1][7] - h0) < 1e-9,
          "restart from 0.02 s: H0 %.6e m kept from the run's state" % (rows[-1][7] if rows else float("nan")))

    # A bad dictionary entry is a FatalIOError naming the keyword.
    text = open(cd).read().replace("threshold       0.8;", "threshold       1.5;")
    open(cd, "w").write(text)
    p = subprocess.run("postProcess", cwd=case, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace")
    check(p.returncode != 0 and "threshold must lie in (0, 1)" in p.stdout, "threshold 1.5 is a clear fatal error")
    shutil.rmtree(work)
    print("%d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
