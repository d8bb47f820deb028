#!/usr/bin/python3
"""An OpenFOAM library of ours (libbfbFunctionObjects.so, built by wmake) loaded into
Debian's standard postProcess through 'libs' in controlDict, on a tiny column case:
serial, and decomposed on 2 ranks.  The bed height has a closed form here: the section
mean is 0.45 below layer L and 1 above, so the 0.8 crossing, interpolated between the
centres of the two 1 mm sections, lies at (L - 0.5 + (0.8-0.45)/(1-0.45)) mm.  Then a
slug (a gas layer across the column under a lifted bed): 'surface first' stops in the
slug, 'surface top' finds the surface of the lifted particles."""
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


def write_field(case, time, layers, slug=None):
    """eps 0.45 below 'layers' sections and 1 above; slug = (lo, hi): eps 0.95 there"""
    os.makedirs(os.path.join(case, time), exist_ok=True)
    values = [0.95 if slug and slug[0] <= j < slug[1] else (0.45 if j < layers else 1.0)
              for j in range(NY) for i in range(NX)]
    with open(os.path.join(case, time, "voidfraction"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class volScalarField; object voidfraction; }\n"
                "dimensions [0 0 0 0 0 0 0];\n"
                "internalField nonuniform List<scalar> %d (%s);\n"
                "boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; }"
                " walls { type zeroGradient; } frontAndBack { type empty; } }\n"
                % (len(values), " ".join(map(str, values))))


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
    for row in rows:
        L = layers["%g" % row[0]]
        expected = (L - 0.5 + (0.8 - 0.45) / (1 - 0.45)) * 1e-3
        mean = (0.45 * L + (NY - L)) / NY
        check(abs(row[4] - expected) < 1e-9, "t=%g: bed height %.6e m, expected %.6e m" % (row[0], row[4], expected))
        check(abs(row[3] - mean) < 1e-12 and row[1] == 0.45 and row[2] == 1.0, "t=%g: min/mean/max" % row[0])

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
        sh("postProcess -time 0", slug)
        h = read_output(slug)[0][4]
        check(abs(h - expected) < 1e-9, "slug, surface %s: bed height %.6e m, expected %.6e m" % (rule, h, expected))
    open(os.path.join(slug, "system", "controlDict"), "w").write(
        original.replace("threshold       0.8;", "threshold       0.8;\n        surface highest;"))
    p = subprocess.run("postProcess -time 0", cwd=slug, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace")
    check(p.returncode != 0 and "surface highest is not a bed surface rule; allowed: first, top" in p.stdout
          and "controlDict" in p.stdout, "surface highest is a fatal error naming the file and the allowed values")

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
