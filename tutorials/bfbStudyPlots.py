"""The parametric study's figures across cases, from DIR/study.json and the case folders
(error bars: the 95% confidence interval of the time average; a mean without an interval
is drawn as an open marker):
  study_bed_height.png       H_bed and dH per case (Table 4)
  study_bubbles.png          N_b and V_b (Eq. 32; the paper's Figs. 9-10) and d_b
  study_db_height.png        d_b against height and h/H_bed with Horio-Nonaka and Darton (Fig. 4)
  study_phases.png           particles in each phase, their Re_p and Nu_p (Table 5; Fig. 12)
  study_heat.png             B/E, T_diff and the convective heat-transfer rate per particle (Fig. 14)
  study_outlet_time.png      outlet mole fractions against time (Fig. 5a)
  study_outlet.png           time-averaged outlet mole fractions of the six species (Fig. 15)
  study_particles_last.png   Re_p, Nu_p and q_gp against the solid fraction at the last
                             written time, marker size by slip velocity (Figs. 11, 13)"""
import glob
import os

import numpy as np

SPECIES = ("CO", "H2", "CH4", "H2O", "CO2", "Ar")


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    # the cases' labels are long: lay the panels out around them (suptitle kept clear)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    tmp = path + ".tmp.%d.png" % os.getpid()
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, path)


def _points(ax, cases, study, name, scale=1.0, label=None, offset=0.0, color=None):
    """One quantity per case: the mean with its 95% interval as an error bar."""
    for i, case in enumerate(cases):
        s = study["cases"][case]["stats"].get(name)
        if not s or s["mean"] is None:
            continue
        y = s["mean"] * scale
        if s["ci95"] is not None:
            ax.errorbar(i + offset, y, yerr=s["ci95"] * scale, fmt="o", color=color, capsize=3,
                        label=label if i == 0 else None)
        else:
            ax.plot(i + offset, y, "o", mfc="none", color=color, label=label if i == 0 else None)


def _case_axis(ax, cases, study, differs):
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(["%s: %s" % (c, differs(study["cases"][c])) for c in cases], fontsize=7, rotation=35,
                       ha="right", rotation_mode="anchor")
    ax.set_xlim(-0.5, len(cases) - 0.5)
    ax.grid(alpha=0.3)


def _panels(plt, study, differs, out, filename, panels, title):
    """panels: [(ylabel, [(name, scale, label)])]"""
    cases = sorted(study["cases"], key=int)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4), squeeze=False)
    for ax, (ylabel, series) in zip(axes[0], panels):
        for k, (name, scale, label) in enumerate(series):
            _points(ax, cases, study, name, scale, label, offset=0.12 * (k - (len(series) - 1) / 2),
                    color="C%d" % k)
        _case_axis(ax, cases, study, differs)
        ax.set_ylabel(ylabel)
        if len(series) > 1 and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    _save(fig, os.path.join(out, filename))
    plt.close(fig)


def outlet_time(plt, study, out, series):
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True)
    for case in sorted(study["cases"], key=int):
        t = np.asarray(series[case]["outlet_t_s"])
        for ax, s in zip(axes.flat, SPECIES):
            ax.plot(t, series[case]["outlet_X"][s], lw=0.8, label="case %s" % case)
    for ax, s in zip(axes.flat, SPECIES):
        ax.set_title("outlet X_%s" % s, fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    axes[0, 0].legend(fontsize=7)
    _save(fig, os.path.join(out, "study_outlet_time.png"))
    plt.close(fig)


def db_height(plt, study, out, series):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for k, case in enumerate(sorted(study["cases"], key=int)):
        g = {name: np.array([np.nan if x is None else x for x in v], dtype=float)
             for name, v in series[case]["profile"].items()}
        h, db, hn, dt = g["h"], g["d_b_mean"], g["d_b_HorioNonaka"], g["d_b_Darton"]
        H = study["cases"][case]["stats"].get("H_bed_m", {}).get("mean") or np.nan
        c = "C%d" % k
        for ax, x in ((axes[0], h * 1e3), (axes[1], h / H)):
            ax.plot(x, db * 1e3, "o", color=c, ms=3, label="case %s" % case)
            ax.plot(x, hn * 1e3, "-", color=c, lw=0.8)
            ax.plot(x, dt * 1e3, "--", color=c, lw=0.8)
    axes[0].set_xlabel("h (mm)")
    axes[1].set_xlabel("h / H_bed")
    for ax in axes:
        ax.set_ylabel("d_b (mm): points; Horio-Nonaka -, Darton --")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    _save(fig, os.path.join(out, "study_db_height.png"))
    plt.close(fig)


def particles_last(plt, study, out, folders):
    import h5py
    cases = sorted(study["cases"], key=int)
    fig, axes = plt.subplots(len(cases), 3, figsize=(12, 2.6 * len(cases)), squeeze=False)
    for row, case in enumerate(cases):
        times = sorted((d for d in glob.glob(os.path.join(folders.get(case, ""), "[0-9]*", "particles.h5"))),
                       key=lambda p: float(os.path.basename(os.path.dirname(p))))
        if not times:  # the case's folder is gone (a study carried over): its summary only
            axes[row, 0].set_title("case %s: no written times here" % case, fontsize=8, loc="left")
            continue
        with h5py.File(times[-1], "r") as f:
            eps_s = 1 - np.asarray(f["gas_fraction"])
            slip = np.asarray(f["slip_velocity"])
            size = 2 + 30 * slip / max(slip.max(), 1e-30)
            for ax, (name, label) in zip(axes[row], (("Re_p", "Re_p"), ("Nu_p", "Nu_p"), ("q_gp", "q_gp (W)"))):
                ax.scatter(eps_s, np.asarray(f[name]), s=size, alpha=0.4, lw=0)
                ax.set_ylabel(label, fontsize=8)
                ax.grid(alpha=0.3)
        axes[row, 0].set_title("case %s, t = %s s (marker size: slip velocity)"
                               % (case, os.path.basename(os.path.dirname(times[-1]))), fontsize=8, loc="left")
    for ax in axes[-1]:
        ax.set_xlabel("solid fraction of the particle's cell")
    _save(fig, os.path.join(out, "study_particles_last.png"))
    plt.close(fig)


def write_figures(study, out, folders, series, differs):
    """All the figures (series: each case's figure_series); returns their file names."""
    plt = _plt()
    _panels(plt, study, differs, out, "study_bed_height.png",
            [("H_bed (mm)", [("H_bed_m", 1e3, "H_bed")]), ("dH (mm)", [("dH_m", 1e3, "dH")])],
            "Bed expansion height (Eq. 31; Table 4)")
    _panels(plt, study, differs, out, "study_bubbles.png",
            [("N_b", [("N_b", 1, "N_b")]), ("V_b (mm3)", [("V_b_m3", 1e9, "V_b")]),
             ("d_b (mm)", [("d_b_m", 1e3, "d_b")])], "Bubbles (Eq. 32; Figs. 9-10)")
    _panels(plt, study, differs, out, "study_phases.png",
            [("particles (%)", [("frac_%s" % p, 100, p) for p in ("BP", "IP", "EP")]),
             ("number-averaged Re_p", [("Re_%s" % p, 1, p) for p in ("BP", "IP", "EP")] + [("Re_mean", 1, "bed")]),
             ("number-averaged Nu_p", [("Nu_%s" % p, 1, p) for p in ("BP", "IP", "EP")] + [("Nu_mean", 1, "bed")])],
            "Phases: bubble (eps_s < 0.2), intermediate, emulsion (> 0.4) (Table 5; Fig. 12)")
    _panels(plt, study, differs, out, "study_heat.png",
            [("B/E", [("BE_ratio", 1, "B/E")]), ("T_diff (K)", [("T_diff_K", 1, "T_diff")]),
             ("q_gp per particle (W)", [("q_particle_W", 1, "q_gp")])], "Heat transfer (Fig. 14)")
    _panels(plt, study, differs, out, "study_outlet.png",
            [("outlet mole fraction", [("X_" + s, 1, s) for s in SPECIES])],
            "Time-averaged outlet composition (Fig. 15)")
    outlet_time(plt, study, out, series)
    db_height(plt, study, out, series)
    particles_last(plt, study, out, folders)
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(out, "study_*.png")))
