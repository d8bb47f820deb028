#!/usr/bin/python3
"""particles.h5 files in the time folders of an OpenFOAM case leave Debian's OpenFOAM
utilities working, and the utilities leave the files alone.

A 4 x 8 x 1 blockMesh column (10 x 20 x 1 mm), times 0, 0.1, 0.2, 0.3, each with
voidfraction and U and a particles.h5 written by the real C writer
(bfbWriteParticlesH5Test, around bfb_particles_h5_write; some particles outside the
mesh, cell -1).  Then foamListTimes, foamToVTK, decomposePar (all times),
reconstructPar (into time folders holding only particles.h5: the fields come back
equal) and bfbBubbles (reads the files; cell -1 skipped and counted) run, and after
each one every particles.h5 has the bytes it had.  foamToVTK and decomposePar warn
once per time folder that particles.h5 is not a FoamFile and skip it (OpenFOAM reads
the header of every file in a time folder); the test checks that those are their
only warnings.

usage: particlesH5Case.py WRITER [BFBBUBBLES]"""
import glob
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bubbles", "python"))
import bfbfoam  # noqa: E402

NX, NY, NZ = 4, 8, 1
LX, LY, LZ = 0.01, 0.02, 0.001  # m
TIMES = ["0", "0.1", "0.2", "0.3"]
NPART = {"0": 0, "0.1": 60, "0.2": 300, "0.3": 1000}  # N = 0 included
passed, failed = 0, 0


def check(ok, what):
    global passed, failed
    print(("PASS " if ok else "FAIL ") + what, flush=True)
    passed += bool(ok)
    failed += not ok


def sh(cmd, cwd):
    p = subprocess.run(cmd, cwd=cwd, shell=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace")
    with open(os.path.join(cwd, "log." + os.path.basename(cmd.split()[0])), "w") as f:
        f.write(p.stdout)
    if p.returncode != 0:
        print(p.stdout[-4000:])
        raise SystemExit("FAIL: '%s' exited with %d" % (cmd, p.returncode))
    return p.stdout


HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"


def write_case(case):
    os.makedirs(os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "constant"))
    files = {
        "system/blockMeshDict": HEADER % ("dictionary", "blockMeshDict") +
        "convertToMeters 0.001;\n"
        "vertices ( (0 0 0) (10 0 0) (10 20 0) (0 20 0) (0 0 1) (10 0 1) (10 20 1) (0 20 1) );\n"
        "blocks ( hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1) );\n"
        "boundary (\n"
        "  inlet  { type patch; faces ((1 5 4 0)); }\n"
        "  outlet { type patch; faces ((3 7 6 2)); }\n"
        "  walls  { type wall;  faces ((0 4 7 3) (2 6 5 1)); }\n"
        "  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }\n);\n" % (NX, NY, NZ),
        "system/controlDict": HEADER % ("dictionary", "controlDict") +
        "application icoFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n"
        "endTime 0.3;\ndeltaT 0.1;\nwriteControl timeStep;\nwriteInterval 1;\n"
        "writeFormat ascii;\nwritePrecision 15;\nwriteCompression off;\ntimeFormat general;\n",
        "system/fvSchemes": HEADER % ("dictionary", "fvSchemes") +
        "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
        "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
        "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n",
        "system/fvSolution": HEADER % ("dictionary", "fvSolution"),
        "system/decomposeParDict": HEADER % ("dictionary", "decomposeParDict") +
        "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n",
    }
    for name, text in files.items():
        with open(os.path.join(case, name), "w") as f:
            f.write(text)


def field_values(t):
    """Distinct per cell and per time, 6 significant digits: exact through writePrecision 15."""
    k = float(t) * 10
    n = NX * NY * NZ
    eps = [round(0.42 + 0.5 * ((c * 7 + int(k) * 3) % n) / n, 6) for c in range(n)]
    U = [(round(0.001 * c, 6), round(0.1 + 0.01 * k, 6), 0.0) for c in range(n)]
    return eps, U


def write_fields(case, t):
    eps, U = field_values(t)
    d = os.path.join(case, t)
    os.makedirs(d, exist_ok=True)
    bf = ("boundaryField { inlet { type %s; } outlet { type zeroGradient; }"
          " walls { type %s; } frontAndBack { type empty; } }\n")
    with open(os.path.join(d, "voidfraction"), "w") as f:
        f.write(HEADER % ("volScalarField", "voidfraction") + "dimensions [0 0 0 0 0 0 0];\n"
                "internalField nonuniform List<scalar> %d (%s);\n" % (len(eps), " ".join(map(repr, eps))) +
                bf % ("zeroGradient", "zeroGradient"))
    with open(os.path.join(d, "U"), "w") as f:
        f.write(HEADER % ("volVectorField", "U") + "dimensions [0 1 -1 0 0 0 0];\n"
                "internalField nonuniform List<vector> %d (%s);\n"
                % (len(U), " ".join("(%r %r %r)" % u for u in U)) +
                bf.replace("inlet { type %s; }", "inlet { type fixedValue; value uniform (0 0.1 0); }")
                % ("noSlip",))


def read_internal(path):
    """internalField of a field as a flat list of floats (bfbfoam: the reader bfbBubbles uses)."""
    return [float(v) for v in bfbfoam.read_field_file(path).ravel()]


def foreign_file_warnings(log, what, expected):
    """OpenFOAM v1912's IOobjectList reads the header of every file in a time folder
    (only backup names such as *.bak, *.orig, *~ are skipped), so a utility that
    lists the fields warns once per time folder it scans that particles.h5 is not a
    FoamFile, and goes on without it.  Checks that these are the only warnings
    and that there are `expected` of them."""
    blocks = log.split("--> FOAM Warning")[1:]
    ours = [b for b in blocks if "particles.h5" in b and "is not the keyword 'FoamFile'" in b]
    check(len(ours) == len(blocks) == expected, "%s: %d warning(s) (expected %d), all 'particles.h5 is "
          "not a FoamFile' (the file is skipped)" % (what, len(blocks), expected))


def digests(case):
    return {t: hashlib.sha256(open(os.path.join(case, t, "particles.h5"), "rb").read()).hexdigest()
            for t in TIMES}


def check_intact(case, ref, after):
    now = digests(case)
    check(now == ref, "after %s: every particles.h5 has its original bytes" % after)
    ok = True
    for t in TIMES:
        with h5py.File(os.path.join(case, t, "particles.h5"), "r") as f:
            ok &= f.attrs["format_version"] == 1 and f["id"].shape == (NPART[t],)
    check(ok, "after %s: every particles.h5 still opens (format_version 1, N as written)" % after)


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    writer = os.path.abspath(sys.argv[1])
    bubbles = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else None
    work = tempfile.mkdtemp(prefix="bfb_particlesH5_")
    case = os.path.join(work, "column")
    write_case(case)
    sh("blockMesh", case)
    box = "-box 0 0 0 %r %r %r %d %d %d" % (LX, LY, LZ, NX, NY, NZ)
    for i, t in enumerate(TIMES):
        write_fields(case, t)
        out = sh("%s %s/%s/particles.h5 %s %d %s -seed %d" % (writer, case, t, t, NPART[t], box, i), case)
        check(("wrote %s/%s/particles.h5: %d particles" % (case, t, NPART[t])) in out, out.strip())
    ref = digests(case)

    # the files are what the format says, the cells are blockMesh's
    n_in, n_out = {}, {}
    for t in TIMES:
        with h5py.File(os.path.join(case, t, "particles.h5"), "r") as f:
            x, c = f["position"][()], f["cell"][()]
            ok = (f.attrs["time"] == float(t) and len(f) == 15 and f["velocity"].shape == (NPART[t], 3)
                  and f["density"].attrs["units"] == "kg/m3" and c.dtype == np.int64)
            ijk = np.floor(x / np.array([LX / NX, LY / NY, LZ / NZ])).astype(int)
            inside = ((ijk >= 0) & (ijk < [NX, NY, NZ])).all(axis=1)
            expect = np.where(inside, ijk[:, 0] + NX * (ijk[:, 1] + NY * ijk[:, 2]), -1)
            n_in[t], n_out[t] = int(inside.sum()), int((~inside).sum())
        check(ok and (c == expect).all(),
              "t=%s: layout, and cell = blockMesh cell or -1 (%d inside, %d outside)" % (t, n_in[t], n_out[t]))
        entries = sorted(os.listdir(os.path.join(case, t)))
        check(entries == ["U", "particles.h5", "voidfraction"], "t=%s: the writer left nothing else: %s" % (t, entries))

    # foamListTimes: the times, nothing more and nothing less
    out = sh("foamListTimes", case)
    check(out.split() == TIMES[1:], "foamListTimes: %s" % out.split())
    out = sh("foamListTimes -withZero", case)
    check(out.split() == TIMES, "foamListTimes -withZero: %s" % out.split())
    check_intact(case, ref, "foamListTimes")

    # foamToVTK: one volume file per time, with the fields
    out = sh("foamToVTK", case)
    vtk = sorted(glob.glob(os.path.join(case, "VTK", "*", "internal.vtu")))
    check(len(vtk) == len(TIMES), "foamToVTK wrote %d volume files: %s"
          % (len(vtk), [os.path.relpath(v, case) for v in vtk]))
    check(all(b"Name='voidfraction'" in open(v, "rb").read() and b"Name='U'" in open(v, "rb").read() for v in vtk),
          "foamToVTK: voidfraction and U in every volume file")
    foreign_file_warnings(out, "foamToVTK", len(TIMES))
    check_intact(case, ref, "foamToVTK")

    # decomposePar: all times; the whole-mesh particles.h5 stays in the case folders only
    out = sh("decomposePar -force -time 0:", case)
    foreign_file_warnings(out, "decomposePar", len(TIMES))
    ok = all(os.path.isfile(os.path.join(case, "processor%d" % p, t, f))
             for p in (0, 1) for t in TIMES for f in ("U", "voidfraction"))
    check(ok, "decomposePar: U and voidfraction of every time on both processors")
    check(not glob.glob(os.path.join(case, "processor*", "*", "particles.h5")),
          "decomposePar: particles.h5 not copied into processor*/ (it is whole-mesh data)")
    out = sh("foamListTimes -processor -withZero", case)
    check(out.split() == TIMES, "foamListTimes -processor: %s" % out.split())
    check_intact(case, ref, "decomposePar")

    # reconstructPar into time folders that hold only particles.h5
    orig = {}
    for t in TIMES:
        for f in ("U", "voidfraction"):
            p = os.path.join(case, t, f)
            orig[(t, f)] = read_internal(p)
            os.remove(p)
    out = sh("reconstructPar -withZero", case)
    foreign_file_warnings(out, "reconstructPar", 0)
    same = all(read_internal(os.path.join(case, t, f)) == v for (t, f), v in orig.items())
    check(same, "reconstructPar: U and voidfraction of every time equal the originals")
    check_intact(case, ref, "reconstructPar")

    # bfbBubbles reads the files (N = 0 at time 0): cell -1 skipped and counted
    if bubbles:
        p = subprocess.run([bubbles, "-case", case, "-quiet", "-freeboard", "none"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        print(p.stdout.strip())
        check(p.returncode == 0, "bfbBubbles ran on the case (exit %d)" % p.returncode)
        if p.returncode == 0:
            with h5py.File(os.path.join(case, "postProcessing", "bubbles", "bubbles.h5"), "r") as f:
                n, no = list(f["particles/n"][()]), list(f["particles/n_outside"][()])
            check(n == [n_in[t] for t in TIMES] and no == [n_out[t] for t in TIMES],
                  "bfbBubbles: particles analysed %s, outside the mesh %s" % (n, no))
            check("particle record(s) with cell -1 (outside the mesh) skipped" in p.stdout,
                  "bfbBubbles: reports the skipped particles")
        check_intact(case, ref, "bfbBubbles")
    else:
        print("SKIP bfbBubbles (not built)")

    if not failed:
        shutil.rmtree(work)
    else:
        print("case kept in", work)
    print("%d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
