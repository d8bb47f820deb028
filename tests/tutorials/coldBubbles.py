#!/usr/bin/python3
"""The coldBFB tutorial's claim "bubbles form and burst", checked on the quick variant
as a user runs it: ./Allrun -np 2 (2 ranks, its plots and bfbBubbles included) to
0.2 s, with results written every 2 ms so that bfbBubbles can follow a bubble from frame
to frame (a void's top moves about one 0.5 mm cell per 2 ms).  The quick column is 5 mm
wide, so its bubbles grow to the column's width (slugs: Kunii & Levenspiel,
Fluidization Engineering, 2nd ed., ch. 6, slugging when d_b approaches D_t) and lift
the bed before they burst.  Asserted from postProcessing/bubbles/bubbles.h5:
  - bubbles form: voids of at least 2 mm (4 cells) in at least 40% of the frames after
    the first 10 ms, at least 3 separately tracked ones, starting in the lower half of
    the bed;
  - bubbles rise: the top of the tracked voids moves up;
  - bubbles burst: a void near the bed surface disappears between two frames while the
    freeboard (the gas connected to the outlet) gains at least half of its gas volume,
    in at least 2 separate episodes;
  - the bed surface heaves with them (H_bed, bfbBubbles -bedSurface top, varies by at
    least 2 mm).
Also the particles in ParaView: the solver's <case>/particles.xdmf lists every written
time, and ParaView's XDMF Reader returns each time's particles.h5 exactly (the master
writes the whole bed on 2 ranks).
usage: coldBubbles.py [--keep DIR] [--endTime s]"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import bfbxdmf  # noqa: E402
from bfbtest import check, copy_tutorial, finish  # noqa: E402

WRITE_INTERVAL = 0.002  # s
CELL = 0.0005           # m, the quick mesh (Table 2's cell size)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--endTime", type=float, default=0.2)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_coldBubbles_")
    case = os.path.join(work, "coldBFB")
    if not os.path.isdir(case):
        copy_tutorial("coldBFB", case)
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", repr(a.endTime),
                        "-writeInterval", repr(WRITE_INTERVAL)], cwd=case)
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    check(p.returncode == 0 and "End" in log, "coldBFB quick ran on 2 ranks to t = %g s" % a.endTime)
    h5name = os.path.join(case, "postProcessing", "bubbles", "bubbles.h5")
    check(os.path.isfile(h5name), "bfbBubbles wrote %s" % h5name)
    check(os.path.isfile(os.path.join(case, "postProcessing", "coldBFB.png")), "the tutorial's plot was written")

    with h5py.File(h5name, "r") as f:
        per = f["perTime"]
        times = per["time"][()]
        n_b = per["N_b"][()]
        h_bed = per["H_bed"][()]
        b = f["bubbles"]
        b_time, b_track = b["time"][()], b["track"][()]
        b_d = b["d_b"][()]
        b_top = b["bbox_max"][()][:, 1]
        b_bottom = b["bbox_min"][()][:, 1]
        b_v = b["V_gas"][()]
        v_freeboard = per["V_freeboard"][()]
    nt = len(times)
    check(nt >= 0.9 * a.endTime / WRITE_INTERVAL, "bfbBubbles analysed %d written times" % nt)
    # the first 10 ms: the bed starts from rest, the first void grows at the distributor
    developed = times > 0.01
    big = b_d >= 4 * CELL
    frames_with_bubble = np.array([np.any(big & (b_time == t)) for t in times])
    share = frames_with_bubble[developed].mean()
    print("bubbles of d_b >= %.1f mm in %.0f%% of the %d frames after 10 ms; N_b mean %.2f, max %d; "
          "d_b up to %.2f mm" % (4 * CELL * 1e3, 100 * share, developed.sum(), n_b[developed].mean(),
                                 n_b.max(), 1e3 * b_d.max()))
    check(share >= 0.4, "bubbles form: a bubble of at least 4 cells in %.0f%% of the frames (>= 40%%)" % (100 * share))

    # tracks: consecutive frames of one bubble; bubbles of at least 4 cells
    tracks = {}
    for i, k in enumerate(b_track):
        if k >= 0:
            tracks.setdefault(int(k), []).append(i)
    tracks = {k: sorted(v, key=lambda i: b_time[i]) for k, v in tracks.items()
              if len(v) >= 3 and b_d[v].max() >= 4 * CELL}
    rising = [k for k, idx in tracks.items() if b_top[idx[-1]] > b_top[idx[0]]]
    start_low = [k for k, idx in tracks.items()
                 if b_bottom[idx[0]] < 0.5 * h_bed[np.searchsorted(times, b_time[idx[0]])]]
    print("%d tracks of bubbles >= 2 mm over >= 3 frames: tops rising in %d, %d starting in the "
          "lower half of the bed" % (len(tracks), len(rising), len(start_low)))
    check(len(tracks) >= 3, "bubbles form again and again: %d tracked bubbles of >= 2 mm (>= 3)" % len(tracks))
    check(len(rising) >= 0.7 * len(tracks), "bubbles rise: the top of %d of %d tracked bubbles moves up"
          % (len(rising), len(tracks)))
    check(len(start_low) >= 0.7 * len(tracks), "bubbles form low in the bed (%d of %d start in its lower half)"
          % (len(start_low), len(tracks)))

    # A burst: a bubble of >= 2 mm whose top is near the bed surface disappears between
    # two frames, and the freeboard (the gas connected to the outlet) gains at least half
    # of its gas volume at that moment - the void has opened into the freeboard.
    bursts = []
    for j in range(nt - 1):
        here = np.flatnonzero((b_time == times[j]) & big)
        following = set(b_track[b_time == times[j + 1]])
        gain = v_freeboard[j + 1] - v_freeboard[j]
        for i in here:
            if b_track[i] not in following and b_top[i] >= 0.5 * h_bed[j] and gain >= 0.5 * b_v[i]:
                bursts.append((times[j], b_d[i], b_top[i], h_bed[j], b_v[i], gain))
    for t, d, top, h, v, gain in bursts:
        print("  burst after t = %.3f s: d_b %.2f mm, top %.2f mm (bed surface %.2f mm), V_gas %.3g m3, "
              "freeboard gains %.3g m3" % (t, 1e3 * d, 1e3 * top, 1e3 * h, v, gain))
    cycles = 1 + sum(1 for a_, b_ in zip(bursts, bursts[1:]) if b_[0] - a_[0] > 0.02)
    check(len(bursts) >= 2 and cycles >= 2,
          "bubbles burst: %d bursts into the freeboard, in %d separate episodes (>= 2)" % (len(bursts), cycles))
    written = sorted(float(t) for t in os.listdir(case)
                     if os.path.isfile(os.path.join(case, t, "particles.h5")))
    listed = bfbxdmf.xdmf_times(case)
    # the file's times are the particles.h5 'time' attributes (the solver's double), the
    # folders' names OpenFOAM's rounded timeName
    check(len(listed) == len(written) >= nt
          and np.allclose([t for t, _, _ in listed], written, rtol=1e-9, atol=1e-12),
          "the solver's particles.xdmf lists all %d times with particles.h5" % len(written))
    if bfbxdmf.PVBATCH:
        summary = bfbxdmf.read_with_paraview(case, foam=False)
        bfbxdmf.compare(case, summary, check)
    else:
        check(False, "pvbatch found (etc/debian-test-packages)")
    # the tutorial's pictures (bfbSnapshots): the latest time's particles figure with as
    # many discs as particles.h5 holds, and the animation
    snap = os.path.join(case, "postProcessing", "snapshots")
    summary = os.path.join(snap, "snapshots.json")
    if os.path.isfile(summary):
        import json
        s = json.load(open(summary))
        last = s["times"][-1]
        with h5py.File(os.path.join(case, last, "particles.h5"), "r") as f:
            n_file = len(f["id"])
        drawn = [p["particles"] for p in s["panels"] if p.get("panel") == "particles"]
        anim = [f for f in s["files"] if f.startswith("particles.")]
        png = os.path.join(snap, "particles_%s.png" % last)
        check(drawn == [n_file] and os.path.isfile(png) and anim,
              "bfbSnapshots: particles_%s.png with %s discs (particles.h5: %d), animation %s"
              % (last, drawn, n_file, anim))
        if os.path.isfile(png):
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.image as mpimg
            img = mpimg.imread(png)
            h, w = img.shape[:2]
            # the bed: the lower quarter of the picture (the quick column is 30 mm, the bed
            # below about 12 mm), in both panels
            bed = img[int(0.7 * h):int(0.88 * h), :, :3]
            check(h > 600 and w > 300 and bed.std() > 0.05,
                  "particles_%s.png: %d x %d pixels, the bed region not uniform (pixel std %.3f)"
                  % (last, w, h, bed.std()))
    else:
        check(False, "bfbSnapshots wrote %s (log.bfbSnapshots)" % summary)
    heave = np.ptp(h_bed[developed])
    print("bed surface H_bed %.2f .. %.2f mm after 10 ms" % (1e3 * h_bed[developed].min(), 1e3 * h_bed[developed].max()))
    check(heave >= 4 * CELL, "the bed surface heaves by %.2f mm (>= a bubble's 2 mm)" % (1e3 * heave))
    finish()


if __name__ == "__main__":
    main()
