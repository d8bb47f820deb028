"""A study case's latest complete state as one small archive, so that a study can stop on one
machine and go on from the archive on another (Allrun-study -saveState / -state).

What the archive keeps of a case that has not finished (case<N>.tar.xz, its manifest
case<N>.json beside it):
- the case's set-up (system, constant, DEM scripts, the settled bed, the 0 folders), and
  its latest complete written time t (bfbLatestTime): the time folders and DEM/restart.<t>
  from which the coupled run resumes, on the ranks it ran on;
- the function objects' series (postProcessing), every sample from the start;
- of the earlier written times, not their fields but their analysis: bfbBubbles over the
  written times up to t (Allrun -postOnly) becomes postProcessing/bubbleSegments/<first
  time>/, with the particles' mean heat-transfer rate of each time (q_particle.csv), which
  the study's statistics join with the later analyses (bfbStudyStats.bubble_analyses);
- the core seconds of the runs so far (study.cost.json), as the logs are left out.
The manifest holds the case's settings (a state of other settings is refused by name; a
later end time is not another setting: the case goes on to it),
t, the archive's size and its SHA-256, checked before it is unpacked."""
import csv
import hashlib
import io
import json
import os
import shutil
import subprocess
import tarfile
import time

import bfbStudyStats as stats

COST = "study.cost.json"


class StudyStateError(ValueError):
    """A state that cannot be saved or used: named, before anything runs."""


def carried_cost(folder):
    """Core seconds of the runs a restored state had done before, s."""
    path = os.path.join(folder, COST)
    return float(json.load(open(path))["cost_core_s"]) if os.path.exists(path) else 0.0


def _is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def _latest_complete(folder):
    p = subprocess.run(["bfbLatestTime", "-case", folder], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    return p.stdout.strip() if p.returncode == 0 and p.stdout.strip() else None


def _members(folder, latest):
    """The case's files the archive keeps (relative paths), for the latest time name: no logs
    (their cost is carried), no plots (remade), no written time but 0 and the latest."""
    keep_times = {"0", latest}
    out = []
    for root, dirs, files in os.walk(folder):
        rel = os.path.relpath(root, folder)
        parts = [] if rel == "." else rel.split(os.sep)
        if not parts:
            dirs[:] = [d for d in dirs if d != "incompleteTimes" and not (_is_time(d) and d not in keep_times)]
            files = [f for f in files if not f.startswith("log.") and f not in ("study.finished", COST)]
        elif len(parts) == 1 and parts[0].startswith("processor"):
            dirs[:] = [d for d in dirs if not (_is_time(d) and d not in keep_times)]
        elif parts == ["DEM"]:
            files = [f for f in files if not (f.startswith("restart.") and _is_time(f[len("restart."):])
                                              and f[len("restart."):] != latest)]
        elif parts == ["postProcessing"]:
            # the current analysis is kept as a segment
            dirs[:] = [d for d in dirs if d != "bubbles"]
        files = [f for f in files if not f.endswith(".png")]
        # a linked folder is kept as the link (os.walk does not enter it)
        links = [d for d in dirs if os.path.islink(os.path.join(root, d))]
        dirs[:] = [d for d in dirs if d not in links]
        out.extend(f if not parts else os.path.join(rel, f) for f in files + links)
        if parts and not files and not dirs and not links:
            out.append(rel)
    return sorted(out)


def _make_segment(folder, latest):
    """postProcessing/bubbles (the analysis of the times up to latest) as the segment
    bubbleSegments/<first time>/, with each time's mean q_gp."""
    current = os.path.join(folder, "postProcessing", "bubbles")
    summary = os.path.join(current, "bubbles_summary.csv")
    if not os.path.isfile(summary):
        raise StudyStateError("%s: Allrun -postOnly wrote no postProcessing/bubbles/bubbles_summary.csv "
                              "(log.bfbBubbles)" % folder)
    with open(summary) as f:
        times = [float(r["time"]) for r in csv.DictReader(f)]
    if not times:
        raise StudyStateError("%s: bfbBubbles analysed no written time up to %s" % (folder, latest))
    segment = os.path.join(folder, "postProcessing", stats.SEGMENTS, "%.12g" % times[0])
    tmp = segment + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for name in ("bubbles_summary.csv", "bubbles.h5"):
        shutil.copy2(os.path.join(current, name), tmp)
    q = stats.particle_heat_rates(folder, times)
    with open(os.path.join(tmp, stats.PARTICLE_HEAT), "w") as f:
        f.write("time,q_gp_mean_W\n")
        for t, v in zip(times, q):
            f.write("%.12g,%.17g\n" % (t, v))
    shutil.rmtree(segment, ignore_errors=True)
    os.replace(tmp, segment)
    return times


def save(folder, dest, case, settings, allrun_post, cost_core_s):
    """Writes dest/case<N>.tar.xz and dest/case<N>.json from the stopped case folder; returns
    the manifest.  allrun_post: the command (list) that analyses the case's written times."""
    latest = _latest_complete(folder)
    if latest is None or float(latest) <= 0:
        raise StudyStateError("case %d: %s has no complete written time after 0: nothing to save"
                              % (case, folder))
    with open(os.path.join(folder, "log.study"), "a") as log:
        p = subprocess.run(allrun_post, cwd=folder, stdout=log, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise StudyStateError("case %d: %s failed (exit %d): see %s" % (case, " ".join(allrun_post), p.returncode,
                                                                       os.path.join(folder, "log.study")))
    latest = _latest_complete(folder)
    times = _make_segment(folder, latest)
    os.makedirs(dest, exist_ok=True)
    archive = os.path.join(dest, "case%d.tar.xz" % case)
    tmp = archive + ".tmp.%d" % os.getpid()
    with tarfile.open(tmp, "w:xz") as tar:
        for rel in _members(folder, latest):
            tar.add(os.path.join(folder, rel), arcname=os.path.join("case%d" % case, rel), recursive=False)
        # the cost goes into the archive only: in the folder it would count twice with its logs
        cost = json.dumps(dict(cost_core_s=cost_core_s)).encode()
        info = tarfile.TarInfo(os.path.join("case%d" % case, COST))
        info.size, info.mtime = len(cost), time.time()
        tar.addfile(info, io.BytesIO(cost))
    with open(tmp, "rb") as f:
        os.fsync(f.fileno())
    os.replace(tmp, archive)
    manifest = dict(case=case, settings=settings, time_s=float(latest), written_times_analysed=len(times),
                    cost_core_s=cost_core_s, bytes=os.path.getsize(archive), sha256=_sha256(archive))
    path = os.path.join(dest, "case%d.json" % case)
    with open(path + ".tmp", "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
    os.replace(path + ".tmp", path)
    return manifest


def manifest_of(source, case):
    """The manifest of case's state in source, or None when it holds none."""
    path = os.path.join(source, "case%d.json" % case)
    return json.load(open(path)) if os.path.exists(path) else None


def check(source, case, settings):
    """The manifest of case's state in source (None when it holds none); a named error when
    the state was saved with other settings (a later end time is allowed: the run goes on
    to it) or is damaged."""
    m = manifest_of(source, case)
    if m is None:
        return None
    saved = dict(m.get("settings") or {})
    # states saved before the settings named the contact all ran LIGGGHTS's hooke/stiffness
    saved.setdefault("contact", "hooke/stiffness")
    wanted = dict(settings)
    if saved.pop("endTime", None) is None or saved != {k: v for k, v in wanted.items() if k != "endTime"}:
        raise StudyStateError("-state %s: case %d's state was saved with %s, not this study's %s"
                              % (source, case, json.dumps(dict(saved, endTime=(m.get("settings") or {}).get("endTime")),
                                                          sort_keys=True),
                                 json.dumps(settings, sort_keys=True)))
    if not m["time_s"] < settings["endTime"]:
        raise StudyStateError("-state %s: case %d's state is at t = %g s, not before this study's -endTime %g"
                              % (source, case, m["time_s"], settings["endTime"]))
    archive = os.path.join(source, "case%d.tar.xz" % case)
    if not os.path.exists(archive) or os.path.getsize(archive) != m["bytes"] or _sha256(archive) != m["sha256"]:
        raise StudyStateError("-state %s: case%d.tar.xz is missing or is not the archive its manifest case%d.json "
                              "describes (%d bytes, SHA-256 %s)" % (source, case, case, m["bytes"], m["sha256"]))
    return m


def restore(source, case, folder):
    """Unpacks case's state into folder (which must not exist), through a temporary folder."""
    tmp = folder + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    with tarfile.open(os.path.join(source, "case%d.tar.xz" % case)) as tar:
        for member in tar.getmembers():
            if member.name.startswith("/") or ".." in member.name.split("/") or not (member.isfile() or member.isdir()
                                                                                  or member.issym()):
                raise StudyStateError("-state %s: case%d.tar.xz holds %s, not a case file" % (source, case,
                                                                                             member.name))
        tar.extractall(tmp)
    os.replace(os.path.join(tmp, "case%d" % case), folder)
    shutil.rmtree(tmp, ignore_errors=True)


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
