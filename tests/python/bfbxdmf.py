"""A case's particles read back through ParaView's XDMF Reader (Debian's paraview and
python3-paraview: etc/debian-test-packages), compared with the particles.h5 files
themselves (h5py): the particle count, the positions and every dataset as point data,
at every time of <case>/particles.xdmf.  With foam=True, ParaView's OpenFOAM reader
opens the case's gas fields in the same session (one scene: particles and gas).

pvbatch runs a small script that saves what the reader returns (numpy .npy files);
the comparison is here, in the test's own Python."""
import json
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np

PVBATCH = shutil.which("pvbatch")

READER = r'''
import json, sys, os
import numpy as np
from paraview.simple import XDMFReader, OpenFOAMReader
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy
xdmf, out, foam = sys.argv[1], sys.argv[2], sys.argv[3]
r = XDMFReader(FileNames=[xdmf])
times = list(r.TimestepValues) if hasattr(r.TimestepValues, "__len__") else [r.TimestepValues]
summary = {"times": times, "frames": []}
for k, t in enumerate(times):
    r.UpdatePipeline(t)
    d = servermanager.Fetch(r)
    frame = {"time": t, "n": d.GetNumberOfPoints(), "arrays": []}
    if d.GetNumberOfPoints() > 0:
        np.save(os.path.join(out, "%d_points.npy" % k), vtk_to_numpy(d.GetPoints().GetData()))
    pd = d.GetPointData()
    for a in range(pd.GetNumberOfArrays()):
        name = pd.GetArrayName(a)
        frame["arrays"].append(name)
        np.save(os.path.join(out, "%d_%s.npy" % (k, name)), vtk_to_numpy(pd.GetArray(a)))
    summary["frames"].append(frame)
if foam != "-":
    g = OpenFOAMReader(FileName=foam)
    g.MeshRegions = ["internalMesh"]
    g.CellArrays = list(g.CellArrays.Available)
    g.UpdatePipeline(max(g.TimestepValues) if hasattr(g.TimestepValues, "__len__") else g.TimestepValues)
    m = servermanager.Fetch(g)
    block = m.GetBlock(0)
    summary["foam"] = {"cells": block.GetNumberOfCells(),
                       "arrays": [block.GetCellData().GetArrayName(a)
                                  for a in range(block.GetCellData().GetNumberOfArrays())]}
json.dump(summary, open(os.path.join(out, "summary.json"), "w"))
'''


def xdmf_times(case):
    """[(time, h5 path relative to the case, n)] as <case>/particles.xdmf lists them."""
    root = ET.parse(os.path.join(case, "particles.xdmf")).getroot()
    out = []
    for grid in root.iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        t = float(grid.find("Time").get("Value"))
        n = int(grid.find("Topology").get("NumberOfElements"))
        item = grid.find("Geometry/DataItem")
        h5 = item.text.split(":")[0] if item.get("Format") == "HDF" else None
        out.append((t, h5, n))
    return out


def read_with_paraview(case, foam=False):
    """What ParaView's XDMF Reader returns for <case>/particles.xdmf:
    {"times": [...], "frames": [{"time", "n", "points", "arrays": {name: array}}], "foam": ...}."""
    out = tempfile.mkdtemp(prefix="bfb_xdmf_")
    try:
        foam_file = "-"
        if foam:
            foam_file = os.path.join(case, os.path.basename(os.path.abspath(case)) + ".foam")
            open(foam_file, "a").close()
        script = os.path.join(out, "reader.py")
        with open(script, "w") as f:
            f.write(READER)
        p = subprocess.run([PVBATCH, script, os.path.join(case, "particles.xdmf"), out, foam_file],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                           errors="replace", timeout=600)
        path = os.path.join(out, "summary.json")
        if p.returncode != 0 or not os.path.isfile(path):
            raise RuntimeError("pvbatch failed (%d):\n%s" % (p.returncode, p.stdout[-3000:]))
        summary = json.load(open(path))
        for k, frame in enumerate(summary["frames"]):
            pts = os.path.join(out, "%d_points.npy" % k)
            frame["points"] = np.load(pts) if os.path.isfile(pts) else np.zeros((0, 3))
            frame["arrays"] = {a: np.load(os.path.join(out, "%d_%s.npy" % (k, a))) for a in frame["arrays"]}
        summary["log"] = p.stdout
        return summary
    finally:
        shutil.rmtree(out, ignore_errors=True)


def compare(case, summary, check):
    """check(ok, what) for every frame: count, time, positions and all datasets equal to
    the particles.h5 of that time (exactly: the reader passes the doubles through)."""
    listed = xdmf_times(case)
    check(len(summary["frames"]) == len(listed),
          "ParaView's XDMF Reader sees %d times of %d listed" % (len(summary["frames"]), len(listed)))
    bad = []
    for frame, (t, h5, n) in zip(summary["frames"], listed):
        if h5 is None:
            if frame["n"] != 0:
                bad.append("t = %g: %d points for an empty time" % (t, frame["n"]))
            continue
        with h5py.File(os.path.join(case, h5), "r") as f:
            if abs(frame["time"] - f.attrs["time"]) > 1e-12 * max(1.0, abs(t)):
                bad.append("t = %g: reader time %r" % (t, frame["time"]))
            if frame["n"] != len(f["id"]) or frame["n"] != n:
                bad.append("t = %g: %d points, file %d, listed %d" % (t, frame["n"], len(f["id"]), n))
                continue
            if not np.array_equal(frame["points"], f["position"][()]):
                bad.append("t = %g: positions differ" % t)
            for name in f.keys():
                if name == "position":
                    continue
                got = frame["arrays"].get(name)
                want = f[name][()]
                if got is None or not np.array_equal(got.reshape(want.shape), want):
                    bad.append("t = %g: dataset %s %s" % (t, name, "missing" if got is None else "differs"))
    for b in bad[:10]:
        print("  " + b)
    check(not bad, "every frame read by ParaView equals its particles.h5 (count, positions, %d datasets)"
          % (1 + max([len(f["arrays"]) for f in summary["frames"]] or [0])))
