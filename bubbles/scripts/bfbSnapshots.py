#!/usr/bin/python3
"""bfbSnapshots: pictures of the bed from an OpenFOAM case of BFBcoupling, as the paper's
Figs. 6-8 show it, and an animation over the written times.

usage: bfbSnapshots [-case DIR ...] [-time T[,T...] | -latestTime | -allTimes]
                    [-figures particles,species,rates] [-fields A,B,...] [-bubbles]
                    [-animate] [-format mp4|gif] [-every N] [-out DIR] [-dpi N]

  -case DIR     a case folder (default .); several: side-by-side panels, one column per
                case, on common colour scales (the cases of a study)
  -time T,...   the times to draw (default: -latestTime)
  -allTimes     every written time
  -figures      which figures (default: all that the case has fields for):
                  particles  gas fraction with the particles as discs coloured by their
                             vertical velocity (Fig. 6); the gas alone without particles.h5
                  species    mass fractions of CH4, CO, CO2, H2, H2O (Fig. 7)
                  rates      the reaction rates R1 and R2 (Fig. 8)
  -fields A,... also a figure of any fields of the case (vectors as their magnitude) (fields_<time>.png), e.g.
                -fields T,p (only that figure unless -figures is given too)
  -bubbles      outline the bubbles bfbBubbles found (its threshold on the gas fraction,
                from postProcessing/bubbles/bubbles.h5) and mark their centres
  -animate      also an animation of the particles figure over the written times
                (every N-th with -every N): MP4 through ffmpeg when present, else GIF
  -format F     the animation's format: mp4 (ffmpeg) or gif (default: mp4 when ffmpeg is
                installed, else gif)
  -out DIR      where to write (default: <case>/postProcessing/snapshots; required for
                several cases)

Writes <figure>_<time>.png and, with -animate, particles.mp4 (or .gif), each through a
temporary file renamed into place, and snapshots.json: per picture the time, the fields,
their colour ranges and the number of particles drawn.  Fields and meshes are read by
bfbfoam (the reader bfbBubbles uses: ASCII and binary)."""
import argparse
import json
import os
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import bfbfoam  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection, PolyCollection  # noqa: E402

# The particles figure has two panels per case: the gas fraction (with the bubbles), and
# the particles over a faint copy of it ("particles:" marks that panel).
FIGURES = {
    "particles": ["voidfraction", "particles:voidfraction"],
    "species": ["CH4", "CO", "CO2", "H2", "H2O"],
    "rates": ["R1", "R2"],
}


def fields_of(kind):
    """The field names a figure reads."""
    return sorted({panel.split(":")[-1] for panel in FIGURES[kind]})


LABELS = {"voidfraction": r"$\varepsilon_g$", "CH4": r"$Y_{CH_4}$", "CO": r"$Y_{CO}$", "CO2": r"$Y_{CO_2}$",
          "H2": r"$Y_{H_2}$", "H2O": r"$Y_{H_2O}$", "R1": r"$R_1$ (mol/m$^3$/s)", "R2": r"$R_2$ (mol/m$^3$/s)",
          "T": "T (K)", "p": "p (Pa)", "U": "|U| (m/s)", "rho": r"$\rho$ (kg/m$^3$)"}
CMAPS = {"voidfraction": "viridis", "R1": "inferno", "R2": "inferno"}


def fail(message):
    raise SystemExit("bfbSnapshots: error: " + message)


class Case:
    """One case: its mesh, projected onto the x-y plane (the pseudo-2-D beds), its times and
    the particle files."""

    def __init__(self, path):
        if not os.path.isdir(path):
            fail("case %s: no such folder" % path)
        self.path = path
        self.name = os.path.basename(os.path.abspath(path))
        try:
            self.mesh = bfbfoam.Mesh(path)
        except bfbfoam.FoamError as e:
            fail(str(e))
        self.times = [t for t in bfbfoam.times(path) if bfbfoam.fields(path, t)]
        self.particle_times = [t for t in bfbfoam.times(path)
                               if os.path.isfile(os.path.join(path, t, "particles.h5"))]
        m = self.mesh
        # Columns of cells over the depth (z) are averaged: one polygon per x-y footprint.
        key = np.round(np.c_[m.lo[:, 0], m.lo[:, 1], m.hi[:, 0], m.hi[:, 1]] / 1e-9).astype(np.int64)
        self.footprints, self.column = np.unique(key, axis=0, return_inverse=True)
        self.column = self.column.ravel()
        lo, hi = self.footprints[:, :2] * 1e-9, self.footprints[:, 2:] * 1e-9
        self.polygons = np.stack([np.c_[lo[:, 0], lo[:, 1]], np.c_[hi[:, 0], lo[:, 1]],
                                  np.c_[hi[:, 0], hi[:, 1]], np.c_[lo[:, 0], hi[:, 1]]], axis=1)
        self.weights = np.bincount(self.column, weights=m.volumes)
        self.extent = (m.lo[:, 0].min(), m.hi[:, 0].max(), m.lo[:, 1].min(), m.hi[:, 1].max())

    def field(self, time, name):
        """The field averaged over the depth: one value per footprint."""
        try:
            v = bfbfoam.read_field(self.path, time, name, self.mesh)
        except bfbfoam.FoamError as e:
            fail(str(e))
        if v.ndim > 1:
            v = np.linalg.norm(v, axis=1)      # a vector field is drawn as its magnitude
        return np.bincount(self.column, weights=v * self.mesh.volumes) / self.weights

    def particles(self, time):
        """(x, y, d, v_y) of the particles at time, or None when the case has no particles.h5 at all."""
        if not self.particle_times:
            return None
        path = os.path.join(self.path, time, "particles.h5")
        if not os.path.isfile(path):
            fail("%s: no particles.h5 at time %s (the case has particles at %d times: %s)"
                 % (self.path, time, len(self.particle_times), ", ".join(self.particle_times[:8])
                    + (" ..." if len(self.particle_times) > 8 else "")))
        import h5py
        with h5py.File(path, "r") as f:
            x, v, d = f["position"][()], f["velocity"][()], f["diameter"][()]
        return x[:, 0], x[:, 1], d, v[:, 1]

    def bubbles(self, time):
        """(threshold, [(x, y)] centres of bfbBubbles's bubbles at time, H_bed at time (m))."""
        path = os.path.join(self.path, "postProcessing", "bubbles", "bubbles.h5")
        if not os.path.isfile(path):
            fail("%s: -bubbles needs %s (run bfbBubbles on the case first)" % (self.path, path))
        import h5py
        with h5py.File(path, "r") as f:
            threshold = float(f.attrs["threshold"])
            t, c = f["bubbles/time"][()], f["bubbles/centre"][()]
            pt, h = f["perTime/time"][()], f["perTime/H_bed"][()]
        tol = 1e-9 * max(1.0, abs(float(time)))
        here = np.abs(t - float(time)) <= tol
        at = np.flatnonzero(np.abs(pt - float(time)) <= tol)
        if not len(at):
            fail("%s: bfbBubbles did not analyse time %s (%s); run it over the case's times" % (self.path, time, path))
        return threshold, c[here][:, :2], float(h[at[0]])


def drawable_times(case):
    """The times with fields and, when the case has particles at all, with particles.h5
    (the initial time of a coupled case has none)."""
    if not case.particle_times:
        return case.times
    return [t for t in case.times if t in case.particle_times]


def draw_field(ax, case, values, name, vmin, vmax):
    coll = PolyCollection(case.polygons, array=values, cmap=CMAPS.get(name, "viridis"), edgecolors="none")
    coll.set_clim(vmin, vmax)
    ax.add_collection(coll)
    x0, x1, y0, y1 = case.extent
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.tick_params(labelsize=7)
    return coll


def draw_particles(ax, parts, vlim):
    x, y, d, vy = parts
    discs = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.c_[x, y],
                              offset_transform=ax.transData, array=vy, cmap="coolwarm", edgecolors="none")
    discs.set_clim(-vlim, vlim)
    ax.add_collection(discs)
    return discs


def draw_bubbles(ax, case, values, threshold, centres, bed_height):
    """The contour of the gas fraction at bfbBubbles's threshold within the bed (below its
    H_bed at that time), from the footprint values, and the bubbles' centres."""
    lo, hi = case.footprints[:, :2] * 1e-9, case.footprints[:, 2:] * 1e-9
    cx, cy = 0.5 * (lo[:, 0] + hi[:, 0]), 0.5 * (lo[:, 1] + hi[:, 1])
    inside = np.where(cy <= bed_height, values, np.nan)
    xs, ys = np.unique(np.round(cx, 12)), np.unique(np.round(cy, 12))
    if len(xs) * len(ys) == len(values):
        grid = np.full((len(ys), len(xs)), np.nan)
        grid[np.searchsorted(ys, np.round(cy, 12)), np.searchsorted(xs, np.round(cx, 12))] = inside
        ax.contour(xs, ys, grid, levels=[threshold], colors="white", linewidths=0.9)
    else:
        keep = np.isfinite(inside)
        ax.tricontour(cx[keep], cy[keep], inside[keep], levels=[threshold], colors="white", linewidths=0.9)
    if len(centres):
        ax.plot(centres[:, 0], centres[:, 1], "w+", ms=7, mew=1.5)


def field_range(cases, times, name):
    lo, hi = np.inf, -np.inf
    for case in cases:
        for t in times[case.path]:
            v = case.field(t, name)
            lo, hi = min(lo, v.min()), max(hi, v.max())
    if name == "voidfraction":
        lo, hi = min(lo, 0.35), 1.0
    return (lo, hi) if hi > lo else (lo, lo + 1e-12)


def save(fig, path, dpi):
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp.png")
    fig.savefig(tmp, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def figure(kind, cases, time_of, ranges, vlim, opts, record):
    """One figure: a row of panels per field, a column per case."""
    names = FIGURES[kind]
    ncols = len(cases) * len(names)
    x0, x1, y0, y1 = cases[0].extent
    height = 6.0                                   # in, of a panel's domain
    width = max(0.9, min(4.0, height * (x1 - x0) / (y1 - y0)))
    fig, axes = plt.subplots(1, ncols, figsize=(ncols * (width + 0.35) + 0.9, height + 2.2), squeeze=False,
                             layout="constrained")
    axes = axes[0]
    drawn = []
    for ci, case in enumerate(cases):
        t = time_of[case.path]
        for fi, panel in enumerate(names):
            ax = axes[ci * len(names) + fi]
            on_particles = panel.startswith("particles:")
            name = panel.split(":")[-1]
            values = case.field(t, name)
            coll = draw_field(ax, case, values, name, *ranges[name])
            n_particles, parts = 0, None
            if on_particles:
                coll.set_alpha(0.35)
                parts = case.particles(t)
                if parts is not None:
                    discs = draw_particles(ax, parts, vlim)
                    n_particles = len(discs.get_offsets())  # what the collection draws
            elif kind == "particles" and opts.bubbles:
                draw_bubbles(ax, case, values, *case.bubbles(t))
            title = "particles" if on_particles else LABELS.get(name, name)
            ax.set_title(("%s\n" % case.name if len(cases) > 1 else "") + title + "\nt = %s s" % t, fontsize=8)
            if ci * len(names) + fi > 0:
                ax.set_yticklabels([])
            # every panel its own bar (the same scale across cases): a bar under
            # several panels would run under the panels between them
            if on_particles and parts is not None:
                cb = fig.colorbar(discs, ax=ax, orientation="horizontal", fraction=0.05, pad=0.01)
                cb.set_label(r"$v_y$ (m/s)", fontsize=7)
            else:
                cb = fig.colorbar(coll, ax=ax, orientation="horizontal", fraction=0.05, pad=0.01)
            cb.ax.tick_params(labelsize=6, rotation=45)
            drawn.append(dict(case=case.path, time=t, figure=kind, field=name, range=list(ranges[name]),
                              particles=n_particles, panel="particles" if on_particles else "field"))
    axes[0].set_ylabel("y (m)", fontsize=7)
    record.extend(drawn)
    return fig


def animate(cases, frames, ranges, vlim, opts, out):
    """The particles figure over the frames (a list of {case: time}); MP4 or GIF.  Without
    the bubble outlines: bfbBubbles need not have analysed every frame."""
    from matplotlib import animation
    opts = argparse.Namespace(**dict(vars(opts), bubbles=False))
    writer_cls = animation.FFMpegWriter if opts.format == "mp4" else animation.PillowWriter
    ext = "." + opts.format
    path = os.path.join(out, "particles" + ext)
    tmp = os.path.join(out, ".particles.tmp" + ext)
    writer = writer_cls(fps=10)
    fig0 = figure("particles", cases, frames[0], ranges, vlim, opts, [])
    size = fig0.get_size_inches()
    plt.close(fig0)
    holder = plt.figure(figsize=size)
    with writer.saving(holder, tmp, opts.dpi):
        for k, frame in enumerate(frames):
            f = figure("particles", cases, frame, ranges, vlim, opts, [])
            f.canvas.draw()
            img = np.asarray(f.canvas.buffer_rgba())
            plt.close(f)
            holder.clf()
            ax = holder.add_axes([0, 0, 1, 1])
            ax.imshow(img)
            ax.axis("off")
            writer.grab_frame()
            print("bfbSnapshots: animation frame %d of %d (t = %s s)" % (k + 1, len(frames),
                                                                     list(frame.values())[0]), flush=True)
    plt.close(holder)
    os.replace(tmp, path)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bfbSnapshots", description=__doc__.split("\n")[0])
    ap.add_argument("-case", action="append", default=None)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("-time", default=None)
    g.add_argument("-latestTime", action="store_true")
    g.add_argument("-allTimes", action="store_true")
    ap.add_argument("-figures", default=None)
    ap.add_argument("-fields", default=None)
    ap.add_argument("-bubbles", action="store_true")
    ap.add_argument("-animate", action="store_true")
    ap.add_argument("-every", type=int, default=1)
    ap.add_argument("-format", default=None)
    ap.add_argument("-out", default=None)
    ap.add_argument("-dpi", type=int, default=150)
    opts = ap.parse_args(argv)
    cases = [Case(p) for p in (opts.case or ["."])]
    if len(cases) > 1 and not opts.out:
        fail("several cases need -out DIR (where the side-by-side figures go)")
    if opts.format is None:
        opts.format = "mp4" if shutil.which("ffmpeg") else "gif"
    if opts.format not in ("mp4", "gif"):
        fail("-format %s: allowed: mp4, gif" % opts.format)
    if opts.format == "mp4" and not shutil.which("ffmpeg"):
        fail("-format mp4 needs ffmpeg (Debian's package ffmpeg); -format gif needs nothing more")
    if opts.every < 1:
        fail("-every %d: must be at least 1" % opts.every)
    for c in cases:
        if not c.times:
            fail("case %s: no time directory with fields" % c.path)
    # the times: the same names in every case (a study's cases write at the same times)
    if opts.allTimes:
        wanted = drawable_times(cases[0])
    elif opts.time:
        wanted = [t.strip() for t in opts.time.split(",") if t.strip()]
    else:
        wanted = [drawable_times(cases[0])[-1]]
    for c in cases:
        missing = [t for t in wanted if t not in c.times]
        if missing and opts.time:
            fail("case %s: no time %s (written: %s ... %s, %d times)"
                 % (c.path, ", ".join(missing), c.times[0], c.times[-1], len(c.times)))
    if not opts.time and len(cases) > 1:
        common = [t for t in wanted if all(t in c.times for c in cases)]
        wanted = common or [min((c.times[-1] for c in cases), key=float)]
    # the figures: what every case has fields for
    present = set.intersection(*[set(bfbfoam.fields(c.path, wanted[-1])) for c in cases])
    chosen = []
    if opts.fields:
        chosen = [n.strip() for n in opts.fields.split(",") if n.strip()]
        unknown = [n for n in chosen if n not in present]
        if unknown:
            fail("-fields: unknown field(s) %s at time %s of %s; allowed (its scalar and vector fields): %s"
                 % (", ".join(unknown), wanted[-1], cases[0].path, ", ".join(sorted(present))))
        FIGURES["fields"] = chosen
    if opts.figures:
        kinds = [k.strip() for k in opts.figures.split(",") if k.strip()]
        for k in kinds:
            if k not in FIGURES:
                fail("-figures: unknown figure '%s'; allowed: %s" % (k, ", ".join(FIGURES)))
            lack = [n for n in fields_of(k) if n not in present]
            if lack:
                fail("-figures %s needs the field(s) %s, which time %s of %s does not have (it has: %s)"
                     % (k, ", ".join(lack), wanted[-1], cases[0].path, ", ".join(sorted(present))))
    elif chosen:
        kinds = []
    else:
        kinds = [k for k in FIGURES if all(n in present for n in fields_of(k))]
    if chosen:
        kinds.append("fields")
        if not kinds:
            fail("case %s has none of the fields the figures draw (%s)"
                 % (cases[0].path, ", ".join(sorted({n for k in FIGURES for n in fields_of(k)}))))
    out = opts.out or os.path.join(cases[0].path, "postProcessing", "snapshots")
    os.makedirs(out, exist_ok=True)
    times_of = {c.path: wanted for c in cases}
    ranges = {n: field_range(cases, times_of, n) for k in kinds for n in fields_of(k)}
    vlim = 1e-3
    if "particles" in kinds or opts.animate:
        for c in cases:
            for t in wanted:
                p = c.particles(t)
                if p is not None and len(p[3]):
                    vlim = max(vlim, float(np.percentile(np.abs(p[3]), 98)))
    record = []
    written = []
    for t in wanted:
        for kind in kinds:
            fig = figure(kind, cases, {c.path: t for c in cases}, ranges, vlim, opts, record)
            path = os.path.join(out, "%s_%s.png" % (kind, t))
            save(fig, path, opts.dpi)
            written.append(path)
            print("bfbSnapshots: wrote %s" % path, flush=True)
    if opts.animate:
        frames_t = [t for t in drawable_times(cases[0]) if all(t in drawable_times(c) for c in cases)][::opts.every]
        frames = [{c.path: t for c in cases} for t in frames_t]
        all_times = {c.path: frames_t for c in cases}
        anim_ranges = dict(ranges)
        anim_ranges["voidfraction"] = field_range(cases, all_times, "voidfraction")
        path = animate(cases, frames, anim_ranges, vlim, opts, out)
        written.append(path)
        print("bfbSnapshots: wrote %s (%d frames)" % (path, len(frames)), flush=True)
    summary = dict(cases=[c.path for c in cases], times=wanted, figures=kinds, panels=record,
                   particle_velocity_range=[-vlim, vlim], files=[os.path.basename(p) for p in written])
    tmp = os.path.join(out, ".snapshots.json.tmp")
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(tmp, os.path.join(out, "snapshots.json"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
