#!/usr/bin/python3
"""<case>/particles.xdmf opens a case's particles in ParaView: its "XDMF Reader"
(pvbatch, Debian's paraview 5.11) returns, at every time, the particle count, the
positions and all 14 other datasets of that time's particles.h5 as point data, equal
to what h5py reads; in the same session ParaView's OpenFOAM reader opens the case's
gas fields (one scene).  Also after decomposePar and reconstructPar of the case
(what a parallel run's user does: particles.h5 stays in the case's time folders, the
master writes it).  A time without particles (t = 0 here) gives no points.
Named errors of bfbParticlesXdmf: a case without particles.h5, an unreadable file.

The case is particlesH5Case.py's blockMesh column, whose particles.h5 files come from
the real writer (bfbWriteParticlesH5Test).

usage: particlesXdmf.py WRITER BFBPARTICLESXDMF"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, HERE)
import bfbxdmf  # noqa: E402
import particlesH5Case as column  # noqa: E402
from bfbtest import check, finish  # noqa: E402


def run(cmd, cwd):
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    writer, tool = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    work = tempfile.mkdtemp(prefix="bfb_particlesXdmf_")
    case = os.path.join(work, "column")
    column.write_case(case)
    column.sh("blockMesh", case)
    box = "-box 0 0 0 %r %r %r %d %d %d" % (column.LX, column.LY, column.LZ, column.NX, column.NY, column.NZ)

    # bad inputs first: no particles.h5 anywhere, then an unreadable one
    p = run([tool, "-case", case], case)
    check(p.returncode == 2 and "no time directory holds a particles.h5" in p.stdout,
          "no particles.h5: exit %d, '%s'" % (p.returncode, p.stdout.strip()))
    os.makedirs(os.path.join(case, "0.05"))
    with open(os.path.join(case, "0.05", "particles.h5"), "w") as f:
        f.write("not HDF5\n")
    p = run([tool, "-case", case], case)
    check(p.returncode == 1 and "0.05/particles.h5" in p.stdout and "cannot open it as HDF5" in p.stdout,
          "an unreadable particles.h5 is named: exit %d, '%s'" % (p.returncode, p.stdout.strip()))
    shutil.rmtree(os.path.join(case, "0.05"))
    p = run([tool, "-case", case, "-bogus"], case)
    check(p.returncode == 2 and "unknown option '-bogus'; allowed: -case" in p.stdout, "an unknown option is named")

    for i, t in enumerate(column.TIMES):
        column.write_fields(case, t)
        column.sh("%s %s/%s/particles.h5 %s %d %s -seed %d" % (writer, case, t, t, column.NPART[t], box, i), case)
    p = run([tool, "-case", case], case)
    print(p.stdout.strip())
    check(p.returncode == 0 and "%d time(s)" % len(column.TIMES) in p.stdout, "bfbParticlesXdmf wrote the case's file")
    listed = bfbxdmf.xdmf_times(case)
    check([t for t, _, _ in listed] == [float(t) for t in column.TIMES]
          and [n for _, _, n in listed] == [column.NPART[t] for t in column.TIMES],
          "particles.xdmf lists the times in order with their counts: %s" % [(t, n) for t, _, n in listed])
    for t in column.TIMES:
        check(sorted(os.listdir(os.path.join(case, t))) == ["U", "particles.h5", "voidfraction"],
              "t=%s: nothing written into the time folder" % t)

    if not bfbxdmf.PVBATCH:
        raise SystemExit("FAIL: pvbatch not found: install etc/debian-test-packages (paraview, python3-paraview)")
    summary = bfbxdmf.read_with_paraview(case, foam=True)
    check(summary["times"] == [float(t) for t in column.TIMES], "ParaView's times: %s" % summary["times"])
    bfbxdmf.compare(case, summary, check)
    ncells = column.NX * column.NY * column.NZ
    foam = summary.get("foam", {})
    check(foam.get("cells") == ncells and "voidfraction" in foam.get("arrays", []) and "U" in foam.get("arrays", []),
          "the same session opens the gas: %s cells, fields %s" % (foam.get("cells"), foam.get("arrays")))
    check(summary["frames"][0]["n"] == 0, "t = 0 without particles: %d points" % summary["frames"][0]["n"])

    # decomposed and reconstructed, as after a parallel run
    column.sh("decomposePar -force -time 0:", case)
    for t in column.TIMES:
        for f in ("U", "voidfraction"):
            os.remove(os.path.join(case, t, f))
    column.sh("reconstructPar -withZero", case)
    p = run([tool, "-case", case], case)
    summary = bfbxdmf.read_with_paraview(case, foam=True)
    check(p.returncode == 0, "after decomposePar and reconstructPar: bfbParticlesXdmf ran")
    bfbxdmf.compare(case, summary, check)
    foam = summary.get("foam", {})
    check(foam.get("cells") == ncells and "voidfraction" in foam.get("arrays", []),
          "reconstructed: the gas opens beside the particles (%s cells)" % foam.get("cells"))
    shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
