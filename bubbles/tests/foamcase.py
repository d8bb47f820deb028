"""Write OpenFOAM polyMesh and field files for the bfbBubbles tests and benchmark.

Meshes follow OpenFOAM's conventions: internal faces first, in upper-triangular
order (by owner, then neighbour), face normals pointing from owner to
neighbour (outwards on the boundary), then the boundary faces patch by patch.
Formats: ASCII or binary (LSB, label=32, scalar=64), optionally gzip-compressed.
"""
import gzip
import os
import subprocess
import sys

import numpy as np

BANNER = """/*--------------------------------*- C++ -*----------------------------------*\\
| written by bubbles/tests/foamcase.py                                        |
\\*---------------------------------------------------------------------------*/
"""


class Mesh:
    """points (P,3); faces: list of int arrays or (F,k) array; owner, neighbour; patches [(name, type, nfaces)]."""

    def __init__(self, points, faces, owner, neighbour, patches):
        self.points = np.asarray(points, float)
        self.faces = faces
        self.owner = np.asarray(owner, np.int32)
        self.neighbour = np.asarray(neighbour, np.int32)
        self.patches = patches
        self.ncells = int(max(self.owner.max(), self.neighbour.max() if len(self.neighbour) else 0)) + 1

    def face_list(self):
        if isinstance(self.faces, np.ndarray):
            return [f for f in self.faces]
        return self.faces

    def geometry(self):
        """Cell centres and volumes, the same algorithm as OpenFOAM (for independent checks)."""
        P = self.points
        fl = self.face_list()
        nf = len(fl)
        fc = np.zeros((nf, 3))
        fa = np.zeros((nf, 3))
        sizes = np.array([len(f) for f in fl]) if not isinstance(self.faces, np.ndarray) else \
            np.full(nf, self.faces.shape[1])
        for k in np.unique(sizes):
            idx = np.nonzero(sizes == k)[0]
            F = self.faces[idx] if isinstance(self.faces, np.ndarray) else np.array([fl[i] for i in idx])
            p = P[F]                                   # (n, k, 3)
            if k == 3:
                fc[idx] = p.mean(1)
                fa[idx] = 0.5 * np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
                continue
            est = p.mean(1, keepdims=True)
            q = np.roll(p, -1, axis=1)
            n = np.cross(q - p, est - p)
            a = np.linalg.norm(n, axis=2)
            c = p + q + est
            fc[idx] = (a[..., None] * c).sum(1) / (3 * a.sum(1))[:, None]
            fa[idx] = 0.5 * n.sum(1)
        nc = self.ncells
        own, nei = self.owner, self.neighbour
        ni = len(nei)
        cest = np.zeros((nc, 3))
        cnt = np.zeros(nc)
        np.add.at(cest, own, fc)
        np.add.at(cnt, own, 1)
        np.add.at(cest, nei, fc[:ni])
        np.add.at(cnt, nei, 1)
        cest /= cnt[:, None]
        vol = np.zeros(nc)
        ctr = np.zeros((nc, 3))
        pv = (fa * (fc - cest[own])).sum(1)
        np.add.at(vol, own, pv)
        np.add.at(ctr, own, pv[:, None] * (0.75 * fc + 0.25 * cest[own]))
        pv = (fa[:ni] * (cest[nei] - fc[:ni])).sum(1)
        np.add.at(vol, nei, pv)
        np.add.at(ctr, nei, pv[:, None] * (0.75 * fc[:ni] + 0.25 * cest[nei]))
        ctr /= vol[:, None]
        return ctr, vol / 3


def _order_internal(own, nei, faces):
    o = np.lexsort((nei, own))
    return own[o], nei[o], faces[o]


def hex_mesh(x, y, z, empty_z=None):
    """Structured hexahedral mesh on node coordinates x, y, z (grading = uneven spacing).
    Patches: inlet (y min), outlet (y max), walls (x min/max, and z in 3-D),
    frontAndBack (z, type empty) when there is one cell in z (or empty_z=True)."""
    x, y, z = (np.asarray(a, float) for a in (x, y, z))
    nx, ny, nz = len(x) - 1, len(y) - 1, len(z) - 1
    if empty_z is None:
        empty_z = nz == 1
    X, Y, Z = np.meshgrid(x, y, z, indexing="ij")
    pts = np.stack([X.transpose(2, 1, 0).ravel(), Y.transpose(2, 1, 0).ravel(), Z.transpose(2, 1, 0).ravel()], 1)

    def P(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    def C(i, j, k):
        return i + nx * (j + ny * k)

    I, J, K = np.meshgrid(np.arange(nx + 1), np.arange(ny + 1), np.arange(nz + 1), indexing="ij")
    own_l, nei_l, f_l = [], [], []
    # x-normal faces at node plane i (normal +x)
    def xf(i, j, k):
        return np.stack([P(i, j, k), P(i, j + 1, k), P(i, j + 1, k + 1), P(i, j, k + 1)], -1)

    def yf(i, j, k):
        return np.stack([P(i, j, k), P(i, j, k + 1), P(i + 1, j, k + 1), P(i + 1, j, k)], -1)

    def zf(i, j, k):
        return np.stack([P(i, j, k), P(i + 1, j, k), P(i + 1, j + 1, k), P(i, j + 1, k)], -1)

    i, j, k = np.meshgrid(np.arange(1, nx), np.arange(ny), np.arange(nz), indexing="ij")
    own_l.append(C(i - 1, j, k).ravel()); nei_l.append(C(i, j, k).ravel()); f_l.append(xf(i, j, k).reshape(-1, 4))
    i, j, k = np.meshgrid(np.arange(nx), np.arange(1, ny), np.arange(nz), indexing="ij")
    own_l.append(C(i, j - 1, k).ravel()); nei_l.append(C(i, j, k).ravel()); f_l.append(yf(i, j, k).reshape(-1, 4))
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(1, nz), indexing="ij")
    own_l.append(C(i, j, k - 1).ravel()); nei_l.append(C(i, j, k).ravel()); f_l.append(zf(i, j, k).reshape(-1, 4))
    own = np.concatenate(own_l); nei = np.concatenate(nei_l); faces = np.concatenate(f_l)
    own, nei, faces = _order_internal(own, nei, faces)

    bo, bf, patches = [], [], []

    def add(name, typ, parts):
        n = 0
        for o, f in parts:
            bo.append(o.ravel()); bf.append(f.reshape(-1, 4)); n += o.size
        patches.append((name, typ, n))

    j0, k0 = np.meshgrid(np.arange(ny), np.arange(nz), indexing="ij")
    i0, kk = np.meshgrid(np.arange(nx), np.arange(nz), indexing="ij")
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    inlet = [(C(i0, 0, kk), yf(i0, 0, kk)[..., ::-1])]
    outlet = [(C(i0, ny - 1, kk), yf(i0, ny, kk))]
    xwalls = [(C(0, j0, k0), xf(0, j0, k0)[..., ::-1]), (C(nx - 1, j0, k0), xf(nx, j0, k0))]
    zsides = [(C(ii, jj, 0), zf(ii, jj, 0)[..., ::-1]), (C(ii, jj, nz - 1), zf(ii, jj, nz))]
    add("inlet", "patch", inlet)
    add("outlet", "patch", outlet)
    if empty_z:
        add("walls", "wall", xwalls)
        add("frontAndBack", "empty", zsides)
    else:
        add("walls", "wall", xwalls + zsides)
    owner = np.concatenate([own] + bo).astype(np.int32)
    allf = np.concatenate([faces] + bf).astype(np.int32)
    m = Mesh(pts, allf, owner, nei.astype(np.int32), patches)
    m.shape = (nx, ny, nz)
    return m


def prism_mesh(p2, tris, z0, z1):
    """Unstructured mesh: triangles (T,3) on 2-D points p2 (N,2), extruded to prisms.
    Patches by boundary-edge position: inlet (y min), outlet (y max), walls; frontAndBack empty."""
    p2 = np.asarray(p2, float)
    N = len(p2)
    pts = np.concatenate([np.c_[p2, np.full(N, z0)], np.c_[p2, np.full(N, z1)]])
    tris = np.asarray(tris)
    cen2 = p2[tris].mean(1)
    edges = {}
    for t, (a, b, c) in enumerate(tris):
        for u, v in ((a, b), (b, c), (c, a)):
            edges.setdefault((min(u, v), max(u, v)), []).append(t)
    ymin, ymax = p2[:, 1].min(), p2[:, 1].max()
    tol = 1e-9 * (ymax - ymin)
    internal, bnd = [], {"inlet": [], "outlet": [], "walls": []}
    for (u, v), ts in edges.items():
        f = [u, v, v + N, u + N]
        if len(ts) == 2:
            o, n = min(ts), max(ts)
            internal.append((o, n, f))
        else:
            o = ts[0]
            name = "inlet" if abs(p2[u, 1] - ymin) < tol and abs(p2[v, 1] - ymin) < tol else \
                   "outlet" if abs(p2[u, 1] - ymax) < tol and abs(p2[v, 1] - ymax) < tol else "walls"
            bnd[name].append((o, -1, f))
    internal.sort(key=lambda e: (e[0], e[1]))
    zc = 0.5 * (z0 + z1)

    def orient(rows):
        """Flip quads whose normal does not point from the owner to the neighbour (or outwards)."""
        o = np.array([r[0] for r in rows], int)
        n = np.array([r[1] for r in rows], int)
        F = np.array([r[2] for r in rows], int).reshape(-1, 4)
        if len(F) == 0:
            return F, o
        p = pts[F]
        nrm = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
        src = np.c_[cen2[o], np.full(len(o), zc)]
        tgt = np.where((n >= 0)[:, None], np.c_[cen2[np.maximum(n, 0)], np.full(len(o), zc)], p.mean(1))
        flip = (nrm * (tgt - src)).sum(1) < 0
        F[flip] = F[flip][:, ::-1]
        return F, o

    F, o = orient(internal)
    faces = list(F)
    owner = list(o)
    nei = [r[1] for r in internal]
    patches = []
    for name, typ in (("inlet", "patch"), ("outlet", "patch"), ("walls", "wall")):
        F, o = orient(bnd[name])
        faces += list(F)
        owner += list(o)
        patches.append((name, typ, len(bnd[name])))
    # front (z0, normal -z) and back (z1, normal +z)
    a_, b_, c_ = tris[:, 0], tris[:, 1], tris[:, 2]
    ccw = ((p2[b_, 0] - p2[a_, 0]) * (p2[c_, 1] - p2[a_, 1]) - (p2[b_, 1] - p2[a_, 1]) * (p2[c_, 0] - p2[a_, 0])) > 0
    front = np.where(ccw[:, None], np.c_[a_, c_, b_], np.c_[a_, b_, c_])
    back = np.where(ccw[:, None], np.c_[a_, b_, c_], np.c_[a_, c_, b_]) + N
    faces += list(front) + list(back)
    owner += list(range(len(tris))) * 2
    patches.append(("frontAndBack", "empty", 2 * len(tris)))
    return Mesh(pts, faces, owner, nei, patches)


def _header(cls, obj, location, binary, note=None):
    h = BANNER + "FoamFile\n{\n    version     2.0;\n    format      %s;\n" % ("binary" if binary else "ascii")
    if binary:
        h += '    arch        "LSB;label=32;scalar=64";\n'
    h += "    class       %s;\n" % cls
    if note:
        h += '    note        "%s";\n' % note
    h += '    location    "%s";\n    object      %s;\n}\n' % (location, obj)
    h += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
    return h.encode()


def _write(path, data, gz):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    for p in (path, path + ".gz"):
        if os.path.exists(p):
            os.remove(p)
    if gz:
        with gzip.open(path + ".gz", "wb", compresslevel=1) as f:
            f.write(data)
    else:
        with open(path, "wb") as f:
            f.write(data)


def _scalars_ascii(v):
    return "\n".join(repr(float(a)) for a in v)


def _list(values, kind, binary):
    """kind: 'scalar', 'vector', 'label'."""
    values = np.asarray(values)
    n = len(values)
    if binary:
        dt = np.int32 if kind == "label" else np.float64
        return b"%d\n(" % n + np.ascontiguousarray(values, dt).tobytes() + b")\n"
    import io
    buf = io.BytesIO()
    fmt = {"label": "%d", "vector": "(%.17g %.17g %.17g)", "scalar": "%.17g"}[kind]
    np.savetxt(buf, values, fmt=fmt)
    return b"%d\n(\n" % n + buf.getvalue() + b")\n"


def write_mesh(case, m, binary=False, gz=False, compact=None):
    d = os.path.join(case, "constant", "polyMesh")
    os.makedirs(d, exist_ok=True)
    note = "nPoints:%d  nCells:%d  nFaces:%d  nInternalFaces:%d" % (len(m.points), m.ncells, len(m.owner), len(m.neighbour))
    loc = "constant/polyMesh"
    _write(os.path.join(d, "points"), _header("vectorField", "points", loc, binary) + _list(m.points, "vector", binary), gz)
    fl = m.face_list()
    if compact is None:
        compact = binary
    if compact:
        sizes = np.array([len(f) for f in fl])
        off = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int32)
        flat = np.concatenate(fl).astype(np.int32)
        data = _header("faceCompactList", "faces", loc, binary) + _list(off, "label", binary) + _list(flat, "label", binary)
    else:
        if isinstance(m.faces, np.ndarray):
            import io
            buf = io.BytesIO()
            k = m.faces.shape[1]
            np.savetxt(buf, m.faces, fmt="%d(" % k + " ".join(["%d"] * k) + ")")
            body = buf.getvalue().decode()
        else:
            body = "\n".join("%d(%s)" % (len(f), " ".join(map(str, f))) for f in fl) + "\n"
        data = _header("faceList", "faces", loc, binary) + ("%d\n(\n%s)\n" % (len(fl), body)).encode()
    _write(os.path.join(d, "faces"), data, gz)
    _write(os.path.join(d, "owner"), _header("labelList", "owner", loc, binary, note) + _list(m.owner, "label", binary), gz)
    _write(os.path.join(d, "neighbour"), _header("labelList", "neighbour", loc, binary, note) + _list(m.neighbour, "label", binary), gz)
    start = len(m.neighbour)
    b = "%d\n(\n" % len(m.patches)
    for name, typ, n in m.patches:
        grp = "\n        inGroups        List<word> 1(wall);" if typ == "wall" else ""
        b += "    %s\n    {\n        type            %s;%s\n        nFaces          %d;\n        startFace       %d;\n    }\n" % (
            name, typ, grp, n, start)
        start += n
    b += ")\n"
    _write(os.path.join(d, "boundary"), _header("polyBoundaryMesh", "boundary", loc, False) + b.encode(), gz)


def write_field(case, time, name, values, mesh, binary=False, gz=False, vector=False, uniform=None):
    """volScalarField (or volVectorField) with calculated/empty boundary entries."""
    cls = "volVectorField" if vector else "volScalarField"
    h = _header(cls, name, str(time), binary)
    body = b"dimensions      [0 0 0 0 0 0 0];\n\n"
    if uniform is not None:
        u = ("(%r %r %r)" % tuple(uniform)) if vector else repr(float(uniform))
        body += ("internalField   uniform %s;\n\n" % u).encode()
    else:
        body += b"internalField   nonuniform List<%s> " % (b"vector" if vector else b"scalar")
        body += _list(values, "vector" if vector else "scalar", binary) + b";\n\n"
    body += b"boundaryField\n{\n"
    for pname, typ, n in mesh.patches:
        if typ == "empty":
            body += ("    %s\n    {\n        type empty;\n    }\n" % pname).encode()
        else:
            body += ("    %s\n    {\n        type zeroGradient;\n    }\n" % pname).encode()
    body += b"}\n"
    _write(os.path.join(case, str(time), name), h + body, gz)


def write_controldict(case):
    d = os.path.join(case, "system")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "controlDict"), "w") as f:
        f.write(_header("dictionary", "controlDict", "system", False).decode())
        f.write("application none;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\n"
                "deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\nwriteFormat ascii;\nwritePrecision 17;\n")
    # minimal fvSchemes/fvSolution so that checkMesh and postProcess run on the case
    with open(os.path.join(d, "fvSchemes"), "w") as f:
        f.write(_header("dictionary", "fvSchemes", "system", False).decode())
        f.write("ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
                "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n")
    with open(os.path.join(d, "fvSolution"), "w") as f:
        f.write(_header("dictionary", "fvSolution", "system", False).decode())
        f.write("solvers {}\n")


# ------------------------------------------------------------------ test helpers

def tool():
    return os.environ["BFBBUBBLES"]


def workdir(name):
    base = os.environ.get("BFB_BUBBLES_WORK", "/tmp/bfbbubbles-tests")
    d = os.path.join(base, name)
    if os.path.exists(d):
        import shutil
        shutil.rmtree(d)
    os.makedirs(d)
    return d


def run(args, expect_ok=True):
    r = subprocess.run([tool()] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if expect_ok and r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        raise SystemExit("bfbBubbles failed: %s" % " ".join(args))
    return r


def run_timed(args, timeout, env=None):
    """bfbBubbles with a time limit: the CompletedProcess, or None when it had to be killed."""
    try:
        return subprocess.run([tool()] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None


def write_particles(path, cells, Re, Nu, q, gas_fraction, drop=None, time=0.1):
    """A particles.h5 of bfb_particles_h5_write's format (format_version 1): cells, Re_p, Nu_p,
    the four heat flows q = (q_gp, q_pp, q_pgp, q_rad) and each particle's gas fraction;
    the other datasets constant. drop: a dataset left out."""
    import h5py
    N = len(cells)
    with h5py.File(path, "w") as f:
        f.attrs["time"] = time
        f.attrs["format_version"] = 1
        data = {
            "id": (np.arange(N, dtype=np.int64), "1"), "position": (np.zeros((N, 3)), "m"),
            "velocity": (np.zeros((N, 3)), "m/s"), "diameter": (np.full(N, 125e-6), "m"),
            "density": (np.full(N, 1680.0), "kg/m^3"), "temperature": (np.full(N, 673.0), "K"),
            "gas_fraction": (np.asarray(gas_fraction, float), "1"), "slip_velocity": (np.zeros(N), "m/s"),
            "Re_p": (Re, "1"), "Nu_p": (Nu, "1"), "q_gp": (q[0], "W"), "q_pp": (q[1], "W"),
            "q_pgp": (q[2], "W"), "q_rad": (q[3], "W"), "cell": (np.asarray(cells, np.int64), "1"),
        }
        for k, (v, u) in data.items():
            if k == drop:
                continue
            d = f.create_dataset(k, data=v)
            d.attrs["units"] = u


OUTPUT_SET = ("bubbles.h5", "bubbles_summary.csv", "bubbles_averages.csv")
MANIFEST = "bubbles_manifest.txt"


def output_set_state(out):
    """What a reader finds in the output directory out, by bubbles_manifest.txt (outset.h):
    ('complete', run_id) when every file it lists has the listed size and CRC-32 and
    bubbles.h5 the run_id; ('none', None) without a manifest; ('incomplete', reason)."""
    import zlib
    import h5py
    path = os.path.join(out, MANIFEST)
    if not os.path.exists(path):
        return "none", None
    run_id, files = None, {}
    for line in open(path):
        w = line.split()
        if w[:1] == ["run_id"]:
            run_id = w[1]
        elif w[:1] == ["file"]:
            files[w[1]] = (int(w[2]), int(w[3], 16))
    if set(files) != set(OUTPUT_SET):
        return "incomplete", "manifest lists %s" % sorted(files)
    for name, (size, crc) in files.items():
        p = os.path.join(out, name)
        if not os.path.exists(p):
            return "incomplete", "%s missing" % name
        data = open(p, "rb").read()
        if len(data) != size or zlib.crc32(data) != crc:
            return "incomplete", "%s does not match the manifest" % name
    with h5py.File(os.path.join(out, "bubbles.h5"), "r") as f:
        rid = f.attrs.get("run_id")
    rid = rid.decode() if isinstance(rid, bytes) else str(rid)
    if rid != run_id:
        return "incomplete", "bubbles.h5 run_id %s, manifest %s" % (rid, run_id)
    return "complete", run_id


def load(case, out=None):
    import h5py
    outdir = out or os.path.join(case, "postProcessing", "bubbles")
    state, info = output_set_state(outdir)
    if state != "complete":
        raise SystemExit("FAIL output set in %s is not complete: %s %s" % (outdir, state, info))
    path = os.path.join(outdir, "bubbles.h5")
    res = {}
    with h5py.File(path, "r") as f:
        for g in f:
            if isinstance(f[g], h5py.Group):
                res[g] = {k: f[g][k][()] for k in f[g] if isinstance(f[g][k], h5py.Dataset)}
        res["attrs"] = dict(f.attrs)
    return res


class Checker:
    def __init__(self):
        self.fails = 0

    def __call__(self, cond, msg):
        print(("ok   " if cond else "FAIL ") + msg)
        if not cond:
            self.fails += 1

    def done(self):
        if self.fails:
            print("%d failure(s)" % self.fails)
            sys.exit(1)
        print("all passed")


def renumber(m, perm):
    """The same mesh with cell c renamed perm[c]; faces re-sorted into OpenFOAM's order."""
    perm = np.asarray(perm)
    ni = len(m.neighbour)
    fl = m.face_list()
    o = perm[m.owner[:ni]]
    n = perm[m.neighbour]
    F = [np.asarray(f) for f in fl]
    swap = o > n
    internal = []
    for i in range(ni):
        if swap[i]:
            internal.append((n[i], o[i], F[i][::-1]))
        else:
            internal.append((o[i], n[i], F[i]))
    internal.sort(key=lambda e: (e[0], e[1]))
    faces = [e[2] for e in internal] + F[ni:]
    owner = [e[0] for e in internal] + list(perm[m.owner[ni:]])
    nei = [e[1] for e in internal]
    return Mesh(m.points, faces, owner, nei, m.patches)


def read_label_field(path):
    """Values of a bubbleLabel field written by bfbBubbles -writeLabels."""
    t = open(path).read()
    i = t.index("internalField")
    body = t[i:].split("(", 1)[1].split(")", 1)[0]
    return np.array(body.split(), float).astype(int)
