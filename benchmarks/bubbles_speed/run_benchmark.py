#!/usr/bin/python3
"""bubbles_speed: bfbBubbles' labelling against scipy.ndimage.label, and the whole tool.

Part 1 (labelling): on structured gas-fraction fields of 1e6 cells (2-D, one
cell thick) and 1e7 cells (3-D), the labelling step of bfbBubbles (threshold +
connected components, with the lower-neighbour lists from the mesh's faces or,
for -vertexConnectivity, from the cells around each point; the same C code and
the same once-per-mesh topology preparation as the tool, called through ctypes
from libbfbbubbles_label.so) and scipy.ndimage.label (threshold + label, with the
cross structure for faces and the full 3^d structure for points) run on the
same in-memory float64 array, alternately, REPEAT times each. On these
blockMesh-ordered meshes bfbBubbles recognises a structured grid (once per mesh)
and labels runs of gas cells along the rows; the general lower-neighbour pass,
which any other mesh gets, is timed in the same loop for comparison. Medians,
the ratio scipy/ours (>= 1: ours at least as fast) and seconds per million
cells are reported; the labels are checked to be identical.

Part 2 (whole tool): bfbBubbles on 2-D cases of growing size with nine time
directories (ASCII and binary fields). The tool times each time directory
itself (reading its fields, labelling, properties, statistics, tracking:
/perTime/elapsed) and its setup (mesh reading and topology: the setup_time
attribute); the per-time cost should grow linearly with the cell count.

usage: run_benchmark.py [--build /tmp/build-bubbles] [--out DIR] [--repeat 5] [--quick] [--label-only]
Results: DIR/bubbles_speed.json and DIR/bubbles_speed.md
(default DIR: benchmarks/results of this repository).
"""
import argparse
import ctypes
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np
import scipy
from scipy import ndimage

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.dont_write_bytecode = True     # keep the source tree clean
sys.path.insert(0, os.path.join(REPO, "bubbles", "tests"))
import foamcase as fc  # noqa: E402

THR = 0.8
NT = 9          # time directories per case in the whole-tool timing


def field(shape, seed=0):
    """Smooth random voidage in [0.35, 1] with about a quarter of the cells above 0.8,
    i.e. many bubble-like blobs of a few to a few hundred cells."""
    rng = np.random.default_rng(seed)
    a = ndimage.gaussian_filter(rng.standard_normal(shape, dtype=np.float32), sigma=2.0, mode="wrap")
    a = (a - a.mean()) / a.std()
    return np.clip(0.7 + 0.15 * a, 0.35, 1.0).astype(np.float64)


def topology(shape):
    """owner/neighbour of the internal faces in OpenFOAM's order (blockMesh numbering:
    x fastest), and the cell-point CSR (8 points per hexahedron)."""
    nz, ny, nx = shape
    n = nx * ny * nz
    c = np.arange(n, dtype=np.int64)
    i, j, k = c % nx, (c // nx) % ny, c // (nx * ny)
    nb = np.stack([np.where(i < nx - 1, c + 1, -1), np.where(j < ny - 1, c + nx, -1),
                   np.where(k < nz - 1, c + nx * ny, -1)], 1)
    own = np.repeat(c, 3).reshape(n, 3)
    keep = nb >= 0
    owner = own[keep].astype(np.int32)
    neighbour = nb[keep].astype(np.int32)        # sorted by owner, then neighbour
    px, py = nx + 1, ny + 1
    base = i + px * (j + py * k)
    offs = np.array([0, 1, px, px + 1, px * py, px * py + 1, px * py + px, px * py + px + 1])
    cp = (base[:, None] + offs[None, :]).astype(np.int32).ravel()
    cp_off = (np.arange(n + 1, dtype=np.int64) * 8).astype(np.int32)
    npoints = px * py * (nz + 1)
    return owner, neighbour, cp_off, cp, npoints


def load_lib(build):
    lib = ctypes.CDLL(os.path.join(build, "lib", "libbfbbubbles_label.so"))
    P = ctypes.c_void_p
    lib.bfb_api_lower.argtypes = [ctypes.c_int, ctypes.c_long, ctypes.c_long, P, P, P, P, P, ctypes.c_long]
    lib.bfb_api_lower.restype = ctypes.c_long
    lib.bfb_api_label.argtypes = [ctypes.c_long, P, P, P, P, ctypes.c_double, P, P, P]
    lib.bfb_api_label.restype = ctypes.c_long
    lib.bfb_api_grid_new.argtypes = [ctypes.c_long, P, P, P, P]
    lib.bfb_api_grid_new.restype = P
    lib.bfb_api_grid_label.argtypes = [P, P, ctypes.c_double, P, P, P]
    lib.bfb_api_grid_label.restype = ctypes.c_long
    lib.bfb_api_grid_free.argtypes = [P]
    return lib


def ptr(a):
    return a.ctypes.data_as(ctypes.c_void_p)


def bench_label(lib, shape, repeat):
    eps = field(shape)
    n = eps.size
    owner, neighbour, cp_off, cp, npoints = topology(shape)
    flat = np.ascontiguousarray(eps.ravel())
    label = np.empty(n, np.int32)
    mask = np.empty(n, np.uint8)
    work = np.empty(n, np.int32)
    # Mesh-topology preparation that bfbBubbles does once per mesh (not timed):
    # the lower-neighbour lists from the faces, or from the cells around each point.
    lower = {}
    for conn, mode, na, a, b in (("face", 0, len(owner), owner, neighbour), ("vertex", 1, npoints, cp_off, cp)):
        lo_off = np.empty(n + 1, np.int32)
        cap = 16 * n
        lo_adj = np.empty(cap, np.int32)
        lo_dom = np.empty(n, np.int32)
        k = lib.bfb_api_lower(mode, n, na, ptr(a), ptr(b), ptr(lo_off), ptr(lo_adj), ptr(lo_dom), cap)
        assert k >= 0
        lo_adj = lo_adj[:k].copy()
        dom = lo_dom if mode == 1 else None
        # the structured-grid recognition bfbBubbles does once per mesh
        dims = np.zeros(4, np.int64)
        grid = lib.bfb_api_grid_new(n, ptr(lo_off), ptr(lo_adj), ptr(dom) if dom is not None else None, ptr(dims))
        lower[conn] = (lo_off, lo_adj, dom, grid, dims[:3].tolist())
    del owner, neighbour, cp_off, cp
    nd = len(shape) if shape[0] > 1 else 2
    arr = eps if shape[0] > 1 else eps[0]
    out = {}
    for conn in ("face", "vertex"):
        structure = ndimage.generate_binary_structure(nd, 1 if conn == "face" else nd)
        lo_off, lo_adj, lo_dom, grid, dims = lower[conn]
        dom_ptr = ptr(lo_dom) if lo_dom is not None else None

        def general():
            return lib.bfb_api_label(n, ptr(lo_off), ptr(lo_adj), dom_ptr, ptr(flat), THR, ptr(label), ptr(mask),
                                     ptr(work))

        def structured():
            # bfbBubbles passes no byte mask on this path (it needs only the labels)
            return lib.bfb_api_grid_label(grid, ptr(flat), THR, ptr(label), None, ptr(work))

        ours = structured if grid else general

        def theirs():
            return ndimage.label(arr > THR, structure=structure)

        ours(); general(); theirs()             # warm up: page in the buffers
        t_ours, t_gen, t_scipy = [], [], []
        for _ in range(repeat):               # alternate, so that all see the same machine state
            t0 = time.perf_counter(); nc = ours(); t_ours.append(time.perf_counter() - t0)
            lab_ours = label.copy()
            t0 = time.perf_counter(); ng = general(); t_gen.append(time.perf_counter() - t0)
            t0 = time.perf_counter(); L, ns = theirs(); t_scipy.append(time.perf_counter() - t0)
        ref = L.ravel().astype(np.int64) - 1
        identical = bool(nc == ns and np.array_equal(ref, lab_ours))
        identical_gen = bool(ng == ns and np.array_equal(ref, label))
        mo, mg, ms = float(np.median(t_ours)), float(np.median(t_gen)), float(np.median(t_scipy))
        out[conn] = dict(cells=n, components=int(nc), gas_fraction=float(mask.mean()), identical_labels=identical,
                         path="structured %dx%dx%d" % tuple(dims) if grid else "general",
                         ours_median_s=mo, scipy_median_s=ms, ratio_scipy_over_ours=ms / mo,
                         ours_min_s=min(t_ours), scipy_min_s=min(t_scipy), ratio_of_minima=min(t_scipy) / min(t_ours),
                         ours_s_per_Mcell=mo / (n / 1e6), scipy_s_per_Mcell=ms / (n / 1e6),
                         general_median_s=mg, ratio_scipy_over_general=ms / mg,
                         general_identical_labels=identical_gen,
                         ours_all_s=t_ours, general_all_s=t_gen, scipy_all_s=t_scipy)
        print("  %-6s %9d cells: ours %.4f s (%s), scipy %.4f s, ratio %.2f, ours %.4f s/Mcell, labels identical: %s;"
              " general path %.4f s, ratio %.2f, identical: %s"
              % (conn, n, mo, out[conn]["path"], ms, ms / mo, mo / (n / 1e6), identical, mg, ms / mg, identical_gen),
              flush=True)
        if grid:
            lib.bfb_api_grid_free(grid)
    return out


def bench_tool(tool, sizes, repeat, workroot):
    rows = []
    for side in sizes:
        nx = ny = side
        m = fc.hex_mesh(np.linspace(0, 1e-3 * nx, nx + 1), np.linspace(0, 1e-3 * ny, ny + 1), [0, 1e-3])
        eps = field((1, ny, nx), seed=side).ravel()
        for binary in (False, True):
            case = os.path.join(workroot, "tool_%d_%s" % (side, "bin" if binary else "ascii"))
            if os.path.exists(case):
                shutil.rmtree(case)
            fc.write_mesh(case, m, binary=binary)
            for t in range(1, NT + 1):
                fc.write_field(case, t, "voidfraction", np.roll(eps, 37 * t), m, binary=binary)

            def run():
                out = os.path.join(case, "out")
                t0 = time.perf_counter()
                subprocess.run([tool, "-case", case, "-quiet", "-freeboard", "none", "-output", out], check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                wall = time.perf_counter() - t0
                with h5py.File(os.path.join(out, "bubbles.h5"), "r") as f:
                    return wall, float(f.attrs["setup_time"]), f["perTime/elapsed"][()]
            runs = [run() for _ in range(repeat)]
            n = nx * ny
            per = float(np.median(np.concatenate([r[2] for r in runs])))
            rows.append(dict(cells=n, format="binary" if binary else "ascii", n_times=NT,
                             wall_s=float(np.median([r[0] for r in runs])),
                             setup_s=float(np.median([r[1] for r in runs])),
                             per_time_s=per, per_time_s_per_Mcell=per / (n / 1e6)))
            x = rows[-1]
            print("  tool %-6s %8d cells: %d times in %.3f s (mesh/setup %.3f s), per time %.4f s = %.3f s/Mcell"
                  % (x["format"], n, NT, x["wall_s"], x["setup_s"], per, per / (n / 1e6)), flush=True)
            shutil.rmtree(case)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="/tmp/build-bubbles")
    ap.add_argument("--out", default=os.path.join(REPO, "benchmarks", "results"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="small sizes, for a smoke test")
    ap.add_argument("--label-only", action="store_true", help="part 1 only, print the table, write nothing")
    args = ap.parse_args()
    tool = os.path.join(args.build, "bin", "bfbBubbles")
    lib = load_lib(args.build)
    res = dict(machine=dict(platform=platform.platform(), processor=platform.processor(), cpus=os.cpu_count(),
                            python=sys.version.split()[0], numpy=np.__version__, scipy=scipy.__version__),
               threshold=THR, repeat=args.repeat, date=time.strftime("%Y-%m-%d %H:%M:%S"))
    shapes = {"2d": (1, 1000, 1000), "3d": (216, 216, 216)}
    if args.quick:
        shapes = {"2d": (1, 200, 200), "3d": (40, 40, 40)}
    print("labelling step (threshold %.2f), median of %d runs" % (THR, args.repeat), flush=True)
    # the 2-D case is cheap: three times the repeats, for a steadier median on a shared machine
    res["labelling"] = {k: bench_label(lib, s, args.repeat * (3 if k == "2d" else 1)) for k, s in shapes.items()}
    if args.label_only:
        return
    sizes = [250, 500, 1000, 1414] if not args.quick else [50, 100]
    print("whole tool, per time directory", flush=True)
    work = tempfile.mkdtemp(prefix="bubbles_speed_")
    try:
        res["tool"] = bench_tool(tool, sizes, max(1, min(args.repeat, 3)), work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for fmt in ("ascii", "binary"):
        r = [x for x in res["tool"] if x["format"] == fmt]
        n = np.array([x["cells"] for x in r], float)
        t = np.array([x["per_time_s"] for x in r])
        slope, icpt = np.polyfit(n / 1e6, t, 1)
        # linear growth: per-Mcell cost of the largest case within a factor of the mid-size one
        res.setdefault("tool_fit", {})[fmt] = dict(slope_s_per_Mcell=float(slope), intercept_s=float(icpt),
                                                   log_log_exponent=float(np.polyfit(np.log(n), np.log(t), 1)[0]))
    os.makedirs(args.out, exist_ok=True)
    name = "bubbles_speed_quick" if args.quick else "bubbles_speed"
    with open(os.path.join(args.out, name + ".json.tmp"), "w") as f:
        json.dump(res, f, indent=1)
    os.replace(os.path.join(args.out, name + ".json.tmp"), os.path.join(args.out, name + ".json"))
    md = ["# bubbles_speed (%s)" % res["date"], "",
          "Machine: %s, %d CPUs; numpy %s, scipy %s. Median of %d runs (3-D; 2-D: %d); threshold eps_g > %.2f." % (
              res["machine"]["platform"], res["machine"]["cpus"], np.__version__, scipy.__version__, args.repeat,
              3 * args.repeat, THR), "",
          "## Labelling step: bfbBubbles against scipy.ndimage.label, same array", "",
          "`ours` is what bfbBubbles runs on these meshes: the structured-grid path (the mesh is recognised once as a",
          "raster-ordered block; runs of gas cells per row, joined to the overlapping runs of the neighbouring earlier",
          "rows). `general` is the path for any other mesh (one union-find pass over each cell's lower neighbours),",
          "timed in the same interleaved loop.", "",
          "| field | connectivity | cells | components | ours median (s) | scipy median (s) | ratio scipy/ours | ours s/Mcell | scipy s/Mcell | ratio of minima | identical labels | general median (s) | ratio scipy/general | general identical |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for k, d in res["labelling"].items():
        for conn, x in d.items():
            md.append("| %s | %s | %d | %d | %.4f | %.4f | %.2f | %.4f | %.4f | %.2f | %s | %.4f | %.2f | %s |" % (
                k, conn, x["cells"], x["components"], x["ours_median_s"], x["scipy_median_s"],
                x["ratio_scipy_over_ours"], x["ours_s_per_Mcell"], x["scipy_s_per_Mcell"], x["ratio_of_minima"],
                x["identical_labels"], x["general_median_s"], x["ratio_scipy_over_general"],
                x["general_identical_labels"]))
    md += ["", "## Whole tool per time directory (parsing, labelling, properties, statistics)", "",
           "| format | cells | whole run, %d times (s) | mesh + setup (s) | per time directory (s) | per time s/Mcell |" % NT,
           "|---|---|---|---|---|---|"]
    for x in res["tool"]:
        md.append("| %s | %d | %.3f | %.3f | %.4f | %.3f |" % (x["format"], x["cells"], x["wall_s"], x["setup_s"],
                                                             x["per_time_s"], x["per_time_s_per_Mcell"]))
    md += [""]
    for fmt, fit in res["tool_fit"].items():
        md.append("- %s: per-time cost = %.3f s/Mcell x N + %.4f s; log-log exponent %.3f (1 = linear)" % (
            fmt, fit["slope_s_per_Mcell"], fit["intercept_s"], fit["log_log_exponent"]))
    with open(os.path.join(args.out, name + ".md.tmp"), "w") as f:
        f.write("\n".join(md) + "\n")
    os.replace(os.path.join(args.out, name + ".md.tmp"), os.path.join(args.out, name + ".md"))
    print("\n".join(md))


if __name__ == "__main__":
    main()
