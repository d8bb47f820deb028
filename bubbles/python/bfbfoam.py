"""OpenFOAM meshes and fields for Python: a ctypes binding of the reader bfbBubbles uses
(bubbles/src/foamio.c, mesh.c), so that ASCII and binary, plain and gzipped files are
read by one parser with one set of named errors ("file:line (byte): expected X, found
Y").  SI units; arrays are numpy.

    mesh = Mesh(case)                 # cell centres, volumes, bounding boxes
    times(case)                       # the time directories, in order of time
    read_field(case, "0.1", "alpha", mesh)   # (ncells,) or (ncells, 3)

The library is $BFB_FOAM_LIBRARY if set, else libbfbbubbles_foam.so in
$BFB_BUILD_DIR/lib, else in build/lib of this checkout (./Allwmake builds it)."""
import ctypes
import gzip
import os
import re

import numpy as np

_HERE = os.path.dirname(os.path.abspath(__file__))
_lib = None


class FoamError(ValueError):
    """A file that is missing, unreadable or not what was asked for; the message names it."""


def library_path():
    explicit = os.environ.get("BFB_FOAM_LIBRARY")
    if explicit:
        return explicit
    build = os.environ.get("BFB_BUILD_DIR") or os.path.join(_HERE, "..", "..", "build")
    return os.path.join(build, "lib", "libbfbbubbles_foam.so")


def _library():
    global _lib
    if _lib is None:
        path = library_path()
        if not os.path.isfile(path):
            raise FoamError("bfbfoam: %s not found: build it with ./Allwmake (or set BFB_BUILD_DIR or "
                            "BFB_FOAM_LIBRARY)" % path)
        lib = ctypes.CDLL(path)
        c, sz, vp, pd = ctypes.c_char_p, ctypes.c_size_t, ctypes.c_void_p, ctypes.POINTER(ctypes.c_double)
        for name, res, args in [("bfb_foam_mesh_open", vp, [c, c, sz]),
                                ("bfb_foam_mesh_cells", ctypes.c_long, [vp]),
                                ("bfb_foam_mesh_geometry", None, [vp, pd, pd, pd, pd]),
                                ("bfb_foam_mesh_close", None, [vp]),
                                ("bfb_foam_read_field", ctypes.c_int, [c, ctypes.c_int, ctypes.c_long, pd, c, sz])]:
            f = getattr(lib, name)
            f.restype, f.argtypes = res, args
        _lib = lib
    return _lib


def _ptr(a):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


class Mesh:
    """constant/polyMesh of a case (undecomposed): ncells, centres (n, 3) m, volumes (n,)
    m3, lo and hi (n, 3) m, the bounding box of each cell's points."""

    def __init__(self, case):
        lib = _library()
        err = ctypes.create_string_buffer(1024)
        handle = lib.bfb_foam_mesh_open(os.fsencode(case), err, len(err))
        if not handle:
            raise FoamError(err.value.decode(errors="replace"))
        try:
            self.case = case
            self.ncells = int(lib.bfb_foam_mesh_cells(handle))
            self.centres = np.empty((self.ncells, 3))
            self.volumes = np.empty(self.ncells)
            self.lo = np.empty((self.ncells, 3))
            self.hi = np.empty((self.ncells, 3))
            lib.bfb_foam_mesh_geometry(handle, _ptr(self.centres), _ptr(self.volumes), _ptr(self.lo), _ptr(self.hi))
        finally:
            lib.bfb_foam_mesh_close(handle)


def times(case):
    """Names of the case's time directories (those whose name is a number), in order of time."""
    out = []
    for name in os.listdir(case):
        try:
            value = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name)):
            out.append((value, name))
    return [name for _, name in sorted(out)]


def _field_class(path):
    """The FoamFile class of path (or path.gz): volScalarField, volVectorField, ..."""
    for p, opener in ((path, open), (path + ".gz", gzip.open)):
        if os.path.isfile(p):
            with opener(p, "rb") as f:
                head = f.read(4096).decode("latin-1")
            m = re.search(r"\bclass\s+(\w+)\s*;", head)
            if not m:
                raise FoamError("%s: no FoamFile header with a class (not an OpenFOAM field file)" % p)
            return m.group(1)
    return None


def fields(case, time):
    """The volScalarField and volVectorField names of a time directory."""
    d = os.path.join(case, time)
    out = []
    for name in sorted(os.listdir(d)):
        base = name[:-3] if name.endswith(".gz") else name
        p = os.path.join(d, base)
        try:
            cls = _field_class(p) if os.path.isfile(os.path.join(d, name)) else None
        except (FoamError, OSError):
            continue
        if cls in ("volScalarField", "volVectorField"):
            out.append(base)
    return out


def read_field(case, time, name, mesh=None):
    """The internal field `name` at `time`: (ncells,) for a volScalarField, (ncells, 3) for a
    volVectorField.  FoamError naming the file when it is missing (with the fields that
    the time has) or not readable."""
    mesh = mesh or Mesh(case)
    path = os.path.join(case, time, name)
    cls = _field_class(path)
    if cls is None:
        d = os.path.join(case, time)
        have = fields(case, time) if os.path.isdir(d) else []
        raise FoamError("%s: no such field%s" % (path, " (the time has: %s)" % ", ".join(have) if os.path.isdir(d)
                                                  else " (no time directory %s)" % time))
    return read_field_file(path, mesh.ncells)

_cells_of_case = {}


def read_field_file(path, ncells=None):
    """The internal field of the file `path` (<case>/<time>/<name>, also under
    processor<N>/): (n,) or (n, 3).  ncells: the cells of its mesh, read from the case two
    folders up when not given (a uniform field needs it)."""
    if ncells is None:
        case = os.path.dirname(os.path.dirname(os.path.abspath(path)))
        if case not in _cells_of_case:
            _cells_of_case[case] = Mesh(case).ncells
        ncells = _cells_of_case[case]
    cls = _field_class(path)
    if cls is None:
        raise FoamError("%s: no such file" % path)
    ncomp = {"volScalarField": 1, "volVectorField": 3}.get(cls)
    if ncomp is None:
        raise FoamError("%s: class %s; allowed: volScalarField, volVectorField" % (path, cls))
    out = np.empty(ncells * ncomp)
    err = ctypes.create_string_buffer(1024)
    if _library().bfb_foam_read_field(os.fsencode(path), ncomp, ncells, _ptr(out), err, len(err)) != 0:
        raise FoamError(err.value.decode(errors="replace"))
    return out if ncomp == 1 else out.reshape(ncells, 3)
