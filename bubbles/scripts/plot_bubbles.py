#!/usr/bin/python3
"""Plots of a bfbBubbles result file (Debian's python3-matplotlib, no display).

usage: plot_bubbles.py bubbles.h5 [outdir]

Writes into outdir (default: beside bubbles.h5):
  bubbles_Nb_Vb.png       N_b and V_b against time (the paper's Fig. 9)
  bubbles_db_profile.png  d_b(h) against Horio-Nonaka and Darton (Fig. 4)
  bubbles_phases.png      bubble / intermediate / emulsion phase volumes (histogram)
  bubbles_rise.png        rise velocity against d_b beside 0.711 sqrt(g d_b)
  bubbles_particles.png   particle phase proportions and heat transfer against
                          solid holdup (Fig. 13), when particles.h5 was analysed
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save(fig, outdir, name):
    path = os.path.join(outdir, name)
    tmp = path + ".tmp.png"
    fig.tight_layout()
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)      # atomic, like the tool's own outputs
    print("wrote", path)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    h5 = sys.argv[1]
    outdir = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(h5))
    os.makedirs(outdir, exist_ok=True)
    with h5py.File(h5, "r") as f:
        P = {k: f["perTime"][k][()] for k in f["perTime"]}
        B = {k: f["bubbles"][k][()] for k in f["bubbles"]}
        R = {k: f["profiles"][k][()] for k in f["profiles"]}
        Ra = dict(f["profiles"].attrs)
        g = float(f.attrs["g"])
        part = None
        if "particles" in f:
            part = {k: f["particles"][k][()] for k in f["particles"] if isinstance(f["particles"][k], h5py.Dataset)}
            part["heat"] = {k: f["particles/heat_vs_holdup"][k][()] for k in f["particles/heat_vs_holdup"]}

    t = P["time"]
    fig, ax = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    ax[0].plot(t, P["N_b"], "o-", ms=3)
    ax[0].set_ylabel("bubble number $N_b$")
    ax[1].plot(t, P["V_b"] * 1e9, "s-", ms=3, color="C1")
    ax[1].set_ylabel("mean bubble volume $V_b$ (mm$^3$)")
    ax[1].set_xlabel("time (s)")
    ax[0].set_title("Bubble number and size (cf. Kong et al. Fig. 9)")
    save(fig, outdir, "bubbles_Nb_Vb.png")

    fig, ax = plt.subplots(figsize=(5, 5))
    h = R["h"] * 1e3
    ok = R["count"] > 0
    if ok.any():
        ax.errorbar(R["d_b_mean"][ok] * 1e3, h[ok], xerr=R["d_b_std"][ok] * 1e3, fmt="o", ms=4, label="bfbBubbles")
    if np.isfinite(R["d_b_HorioNonaka"]).any():
        ax.plot(R["d_b_HorioNonaka"] * 1e3, h, "-", label="Horio-Nonaka")
        ax.plot(R["d_b_Darton"] * 1e3, h, "--", label="Darton")
    else:
        ax.text(0.05, 0.95, "correlations need -U and -Umf (or -dp -rhop with -T0 -feed, or -rhog -mug)",
                transform=ax.transAxes, va="top", fontsize=8)
    ax.set_xlabel("bubble diameter $d_b$ (mm)")
    ax.set_ylabel("height h (mm)")
    ax.set_title("U = %s m/s, U_mf = %s m/s" % (
        "%.3g" % Ra["U"] if np.isfinite(Ra["U"]) else "?", "%.3g" % Ra["U_mf"] if np.isfinite(Ra["U_mf"]) else "?"))
    ax.legend(loc="lower right")
    save(fig, outdir, "bubbles_db_profile.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    tot = P["V_BP"] + P["V_IP"] + P["V_EP"]
    tot[tot == 0] = np.nan
    names = ["bubble phase", "intermediate phase", "emulsion phase"]
    fr = [np.nanmean(P[k] / tot) for k in ("V_BP", "V_IP", "V_EP")]
    sd = [np.nanstd(P[k] / tot) for k in ("V_BP", "V_IP", "V_EP")]
    ax.bar(names, fr, yerr=sd, color=["C0", "C2", "C3"])
    ax.set_ylabel("volume fraction of the bed")
    ax.set_title("Phases by solid holdup (time mean and std)")
    save(fig, outdir, "bubbles_phases.png")

    fig, ax = plt.subplots(figsize=(5, 4))
    u = B["u_rise"]
    ok = np.isfinite(u)
    ax.plot(B["d_b"][ok] * 1e3, u[ok], "o", ms=3, alpha=0.6, label="tracked bubbles")
    d = np.linspace(0, max(B["d_b"].max() if len(B["d_b"]) else 0.01, 1e-3), 100)
    ax.plot(d * 1e3, 0.711 * np.sqrt(g * d), "-", label=r"$0.711\sqrt{g d_b}$")
    ax.set_xlabel("$d_b$ (mm)")
    ax.set_ylabel("rise velocity (m/s)")
    ax.legend()
    save(fig, outdir, "bubbles_rise.png")

    if part is not None:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ok = part["n"] > 0
        for k, c in zip(("BP", "IP", "EP"), ("C0", "C2", "C3")):
            ax[0].plot(part["time"][ok], part["fraction_" + k][ok], "o-", ms=3, color=c, label=k)
        ax[0].set_xlabel("time (s)")
        ax[0].set_ylabel("proportion of particles")
        ax[0].legend()
        H = part["heat"]
        okh = H["count"] > 0
        for k in ("q_gp", "q_pp", "q_pgp", "q_rad", "q_total"):
            ax[1].plot(H["eps_s"][okh], H[k][okh], "o-", ms=3, label=k)
        ax[1].set_xlabel(r"solid holdup $\varepsilon_s$")
        ax[1].set_ylabel("mean heat transfer rate per particle (W)")
        ax[1].legend(fontsize=8)
        ax[1].set_title("cf. Kong et al. Fig. 13")
        save(fig, outdir, "bubbles_particles.png")


if __name__ == "__main__":
    main()
