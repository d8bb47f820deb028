#!/usr/bin/python3
"""Plots the settling of the bed (DEM/post/history.txt) and the solid-fraction profile
of the settled bed (DEM/post/bed.settled), into DEM/post/settlingBed.png; prints a
summary.  usage: plotBed.py DEM/post"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

WIDTH, DEPTH = 0.015, 0.0005  # m, the paper's box (Table 2)


def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    data = np.loadtxt(lines[start + 1:])
    return {c: data[:, k] for k, c in enumerate(cols)}


def main(post):
    hist = np.loadtxt(os.path.join(post, "history.txt"))
    bed = read_dump(os.path.join(post, "bed.settled"))
    y, r = bed["y"], bed["radius"]
    n = len(y)
    # Solid fraction in horizontal slices of one particle diameter (centre-based binning).
    dy = 2 * r.max()
    edges = np.arange(0.0, y.max() + 2 * dy, dy)
    vol, _ = np.histogram(y, bins=edges, weights=4.0 / 3.0 * np.pi * r**3)
    solid = vol / (WIDTH * DEPTH * dy)
    centres = 0.5 * (edges[1:] + edges[:-1])
    # Bed height from the particle volume and the mean solid fraction of the lower half.
    core = solid[: max(1, len(solid) // 2)]
    eps_s = core[1:].mean() if len(core) > 2 else core.mean()
    height = vol.sum() / (eps_s * WIDTH * DEPTH)

    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].semilogy(hist[:, 0] * 1e3, np.maximum(hist[:, 1], 1e-30))
    ax[0].set_xlabel("time (ms)"); ax[0].set_ylabel("kinetic energy (J)"); ax[0].set_title("settling")
    ax[1].plot(hist[:, 0] * 1e3, hist[:, 2] * 1e3, label="bed top")
    ax[1].plot(hist[:, 0] * 1e3, hist[:, 3] * 1e3, label="centre of mass")
    ax[1].set_xlabel("time (ms)"); ax[1].set_ylabel("height (mm)"); ax[1].legend()
    ax[2].plot(solid, centres * 1e3, "o-", ms=3)
    ax[2].axhline(height * 1e3, color="k", ls="--", lw=0.8, label="bed height %.2f mm" % (height * 1e3))
    ax[2].set_xlabel("solid fraction (-)"); ax[2].set_ylabel("height (mm)"); ax[2].legend()
    ax[2].set_title("%d particles, mean solid fraction %.3f" % (n, eps_s))
    fig.tight_layout()
    out = os.path.join(post, "settlingBed.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)  # never leave a half-written plot
    ke_end = hist[-1, 1]
    ke_max = hist[:, 1].max()
    print("settlingBed: %d particles, bed height %.3f mm, solid fraction %.3f, "
          "kinetic energy %.3e J (%.1e of its peak)" % (n, height * 1e3, eps_s, ke_end, ke_end / ke_max))
    print("settlingBed: plot written to %s" % out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "DEM/post")
