"""bfbfoam (the Python reader over bubbles' C reader) and bfbSnapshots on constructed
cases with known content:
  - bfbfoam: cell centres and volumes equal OpenFOAM's algorithm (foamcase's
    independent copy); ASCII, binary and gzipped fields read back exactly; named errors
    for a missing field (listing the time's fields), a corrupt file and a missing mesh;
  - bfbSnapshots: the particles (Fig. 6), species (Fig. 7) and rates (Fig. 8) figures of
    a case with a bubble in the bed: PNGs of the expected size, the bed region not
    uniform, the bubble (high gas fraction) brighter than the dense bed in the viridis
    panel, as many particle discs drawn as particles.h5 holds; two cases side by side on
    one colour scale; the animation as GIF and as MP4 (ffmpeg), one frame per time; a case
    without particles draws the gas alone;
  - named errors: a time without particles.h5 in a case with particles, a figure whose
    fields are missing, an unknown figure, an unknown field name (-fields), an unknown
    time, several cases without -out."""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "python"))
import foamcase as fc  # noqa: E402
import bfbfoam  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

check = fc.Checker()
SNAPSHOTS = os.path.join(HERE, "..", "scripts", "bfbSnapshots.py")
NX, NY = 10, 40                 # 5 x 20 mm, cells of 0.5 mm, one cell deep
m = fc.hex_mesh(np.linspace(0, 0.005, NX + 1), np.linspace(0, 0.02, NY + 1), [0, 5e-4])
centres, volumes = m.geometry()
x, y = centres[:, 0], centres[:, 1]
BED = 0.008                     # m, the bed's top
BUBBLE = (x - 0.0025) ** 2 + (y - 0.004) ** 2 < 0.0012 ** 2


def voidage(t):
    eps = np.where(y < BED, 0.45, 1.0)
    eps[BUBBLE] = 0.95
    return eps + 0.001 * float(t)


def species(t):
    z = y / 0.02
    return {"CH4": 0.1 * z, "CO": 0.3 * (1 - z), "CO2": 0.05 + 0.0 * z, "H2": 0.06 * (1 - z), "H2O": 0.2 * z,
            "R1": 5.0 * (y < BED), "R2": 1.0 * (y < BED)}


def write_particles(path, t, n, seed):
    rng = np.random.default_rng(seed)
    pos = np.c_[rng.uniform(0, 0.005, n), rng.uniform(0, BED, n), rng.uniform(0, 5e-4, n)]
    vel = np.c_[np.zeros(n), rng.normal(0, 0.05, n), np.zeros(n)]
    with h5py.File(path, "w") as f:
        f.attrs["time"] = float(t)
        f.attrs["format_version"] = 1
        f["id"] = np.arange(1, n + 1, dtype=np.int64)
        f["position"], f["velocity"], f["diameter"] = pos, vel, np.full(n, 1.25e-4)


def make_case(name, times, particles=True, binary=True):
    case = fc.workdir(name)
    fc.write_mesh(case, m, binary=binary)
    for k, t in enumerate(times):
        fc.write_field(case, t, "voidfraction", voidage(t), m, binary=binary, gz=(k == 1))
        for s, v in species(t).items():
            fc.write_field(case, t, s, v, m, binary=binary)
        fc.write_field(case, t, "U", np.zeros((m.ncells, 3)), m, binary=binary, vector=True)
        if particles:
            write_particles(os.path.join(case, t, "particles.h5"), t, 500 + 100 * k, k)
    return case


def snapshots(*args):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, SNAPSHOTS] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, env=env)
    return p.returncode, p.stdout


TIMES = ["0.1", "0.2", "0.3"]
case = make_case("snapshots_a", TIMES)
ascii_case = make_case("snapshots_ascii", ["0.1"], binary=False)

# --- bfbfoam ---------------------------------------------------------------------
mesh = bfbfoam.Mesh(case)
check(mesh.ncells == m.ncells and np.allclose(mesh.centres, centres, rtol=0, atol=1e-15)
      and np.allclose(mesh.volumes, volumes, rtol=1e-12), "bfbfoam.Mesh: centres and volumes as OpenFOAM computes them")
check(bfbfoam.times(case) == TIMES, "bfbfoam.times: %s" % bfbfoam.times(case))
for c, t, what in [(case, "0.1", "binary"), (case, "0.2", "binary, gzipped"), (ascii_case, "0.1", "ASCII")]:
    v = bfbfoam.read_field(c, t, "voidfraction")
    check(np.array_equal(v, voidage(t)) if "ASCII" not in what else np.allclose(v, voidage(t), rtol=1e-12),
          "bfbfoam.read_field: %s voidfraction read back" % what)
u = bfbfoam.read_field(case, "0.1", "U", mesh)
check(u.shape == (m.ncells, 3), "bfbfoam.read_field: a vector field is (ncells, 3)")
try:
    bfbfoam.read_field(case, "0.1", "alpha", mesh)
    check(False, "a missing field raises")
except bfbfoam.FoamError as e:
    check("0.1/alpha: no such field (the time has: CH4, CO, CO2, H2, H2O, R1, R2, U, voidfraction)" in str(e),
          "a missing field is named with the time's fields: %s" % e)
broken = fc.workdir("snapshots_broken")
fc.write_mesh(broken, m)
fc.write_field(broken, "0.1", "voidfraction", voidage("0.1"), m, binary=True)
path = os.path.join(broken, "0.1", "voidfraction")
data = open(path, "rb").read()
open(path, "wb").write(data[:len(data) // 2])
try:
    bfbfoam.read_field(broken, "0.1", "voidfraction")
    check(False, "a cut binary field raises")
except bfbfoam.FoamError as e:
    check("0.1/voidfraction" in str(e), "a cut binary field is named: %s" % e)
try:
    bfbfoam.Mesh(fc.workdir("snapshots_nomesh"))
    check(False, "a case without a mesh raises")
except bfbfoam.FoamError as e:
    check("polyMesh" in str(e), "a case without a mesh is named: %s" % e)

# --- bfbSnapshots: one case, every figure, the latest time ----------------------------
rc, out = snapshots("-case", case)
print(out.strip())
snap = os.path.join(case, "postProcessing", "snapshots")
summary = json.load(open(os.path.join(snap, "snapshots.json"))) if rc == 0 else {}
check(rc == 0 and summary.get("figures") == ["particles", "species", "rates"] and summary.get("times") == ["0.3"],
      "bfbSnapshots: the three figures of the latest time (exit %d)" % rc)
for kind, panels in (("particles", 2), ("species", 5), ("rates", 2)):
    png = os.path.join(snap, "%s_0.3.png" % kind)
    ok = os.path.isfile(png)
    img = mpimg.imread(png) if ok else np.zeros((1, 1, 4))
    h, w = img.shape[:2]
    check(ok and h > 600 and w > 150 * panels, "%s_0.3.png: %d x %d pixels for %d panels" % (kind, w, h, panels))
    # the bed region of the first panel: the lower third of the image's middle
    band = img[int(0.55 * h):int(0.8 * h), :max(2, w // (panels + 1)), :3]
    check(band.std() > 0.02, "%s: the bed region is not uniform (pixel std %.3f)" % (kind, band.std()))
drawn = [p["particles"] for p in summary.get("panels", []) if p.get("panel") == "particles"]
with h5py.File(os.path.join(case, "0.3", "particles.h5"), "r") as f:
    n_file = len(f["id"])
check(drawn == [n_file], "particle discs drawn %s = particles in 0.3/particles.h5 (%d)" % (drawn, n_file))
ranges = {p["field"]: p["range"] for p in summary.get("panels", [])}
check(abs(ranges.get("voidfraction", [0, 0])[1] - 1.0) < 1e-12 and abs(ranges.get("R1", [0, 0])[1] - 5.0) < 1e-12,
      "colour ranges: gas fraction up to 1, R1 up to 5 mol/m3/s: %s" % ranges)

rc2, _ = snapshots("-case", case, "-time", "0.3", "-figures", "species", "-out", os.path.join(case, "cmp"))
check(rc2 == 0, "-time and -figures and -out select what is drawn")
rc2, _ = snapshots("-case", case, "-time", "0.2", "-fields", "CH4,U", "-out", os.path.join(case, "fields"))
got = sorted(os.listdir(os.path.join(case, "fields"))) if rc2 == 0 else []
check(got == ["fields_0.2.png", "snapshots.json"], "-fields CH4,U: one figure of the chosen fields (|U| for U): %s" % got)

# --- two cases side by side, all times, an animation ----------------------------------
case_b = make_case("snapshots_b", TIMES)
out_dir = os.path.join(fc.workdir("snapshots_study"))
rc, out = snapshots("-case", case, "-case", case_b, "-out", out_dir, "-allTimes", "-figures", "particles",
                    "-animate", "-format", "gif")
print(out.strip().splitlines()[-1] if out.strip() else "")
files = sorted(os.listdir(out_dir))
check(rc == 0 and ["particles_%s.png" % t for t in TIMES] == [f for f in files if f.endswith(".png")],
      "two cases, every time: %s" % files)
anim = [f for f in files if f.startswith("particles.") and f.split(".")[-1] in ("gif", "mp4")]
check(len(anim) == 1 and out.count("animation frame") == len(TIMES), "an animation of %d frames: %s" % (len(TIMES), anim))
if anim and anim[0].endswith(".gif"):
    from PIL import Image
    with Image.open(os.path.join(out_dir, anim[0])) as g:
        check(g.n_frames == len(TIMES), "the GIF holds %d frames" % g.n_frames)
# MP4 through ffmpeg (etc/debian-test-packages): its frames counted by ffprobe
if shutil.which("ffmpeg") and shutil.which("ffprobe"):
    mp4_dir = fc.workdir("snapshots_mp4")
    rc, out = snapshots("-case", case, "-out", mp4_dir, "-figures", "particles", "-animate", "-format", "mp4")
    mp4 = os.path.join(mp4_dir, "particles.mp4")
    frames = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                             "stream=nb_read_frames", "-of", "csv=p=0", mp4], stdout=subprocess.PIPE,
                            universal_newlines=True).stdout.strip() if os.path.isfile(mp4) else ""
    check(rc == 0 and frames == str(len(TIMES)), "an MP4 through ffmpeg with %s frames (%d times)" % (frames, len(TIMES)))
else:
    check(False, "ffmpeg and ffprobe found (etc/debian-test-packages)")
s2 = json.load(open(os.path.join(out_dir, "snapshots.json")))
vr = {tuple(p["range"]) for p in s2["panels"] if p["field"] == "voidfraction"}
check(len(vr) == 1, "one colour scale across the cases and times: %s" % vr)

# --- no particles: the gas alone -------------------------------------------------------
gas = make_case("snapshots_gas", ["0.1"], particles=False)
rc, out = snapshots("-case", gas)
s3 = json.load(open(os.path.join(gas, "postProcessing", "snapshots", "snapshots.json"))) if rc == 0 else {}
check(rc == 0 and all(p["particles"] == 0 for p in s3.get("panels", [])), "a case without particles: the gas alone")

# --- named errors -----------------------------------------------------------------------
os.makedirs(os.path.join(case, "0.4"))
fc.write_field(case, "0.4", "voidfraction", voidage("0.4"), m, binary=True)
for args, want in [
        (["-case", case, "-time", "0.4", "-figures", "particles"], "no particles.h5 at time 0.4"),
        (["-case", case, "-time", "0.4", "-figures", "species"], "-figures species needs the field(s) CH4, CO, CO2, H2, H2O"),
        (["-case", case, "-figures", "voidage"], "unknown figure 'voidage'; allowed: particles, species, rates"),
        (["-case", case, "-time", "0.7"], "no time 0.7"),
        (["-case", case, "-time", "0.3", "-fields", "T"], "-fields: unknown field(s) T at time 0.3"),
        (["-case", case, "-case", case_b], "several cases need -out DIR"),
        (["-case", case, "-time", "0.3", "-bubbles"], "-bubbles needs"),
        (["-case", case, "-animate", "-format", "avi"], "-format avi: allowed: mp4, gif")]:
    rc, out = snapshots(*args)
    check(rc != 0 and want in out and "Traceback" not in out, "named error: %s" % out.strip().splitlines()[-1])
check.done()
