#!/usr/bin/env python3
"""Recomputes, independently of cinecam, the framing figures a trajectory file reports (issue 15):
per frame the headroom (the crown's row over the frame height) and whether the frame's bottom
edge cuts at a joint line, from the scene's poses and lens and the file's cameras, with the
landmarks and rules of docs/CONVENTIONS.md "Shot sizes". Needs numpy. Usage:

    python3 scripts/check-framing.py SCENE.json TRAJECTORY.json [SCENE.json TRAJECTORY.json ...]

Prints, per pair, the frames compared, the largest headroom difference, the frames whose
joint-line verdict differs (a frame whose joint or sole lies within 1e-4 of the frame height of a
threshold is counted apart: float32 and float64 may round it either way), and the frames it finds
cut at a joint line. Exits 1 when a headroom
differs by more than 1e-3 of the frame height or a verdict differs. Upright frames only (hips to
head at least 0.35 m), as the file gives no headroom for a lying actor. The projection is
scripts/check-adjust-visibility.py's.
"""
import importlib
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
visibility = importlib.import_module("check-adjust-visibility")

HEAD, HIPS, NECK = 4, 0, 3
LEFT_FOOT, LEFT_TOES, RIGHT_FOOT, RIGHT_TOES = 15, 16, 19, 20
# Ankles, knees, waist (Hips), elbows: the joint lines a bottom edge must not cut at.
JOINT_LINES = {15: "left ankle", 19: "right ankle", 14: "left knee", 18: "right knee", 0: "waist", 7: "left elbow", 11: "right elbow"}
GATE_FITS = {"vertical": 0, "horizontal": 1, "fill": 2, "overscan": 3}


def lens(scene):
    i = scene.get("intrinsics", {})
    sw, sh = i.get("sensor_size_mm", [36.0, 24.0])
    w, h = i.get("resolution_px", [1920, 1080])
    return {"sensor_width_mm": sw, "sensor_height_mm": sh, "width_px": w, "height_px": h,
            "gate_fit": GATE_FITS[i.get("gate_fit", "horizontal")], "near_clip_m": i.get("near_clip_m", 0.1)}, i.get("focal_length_mm", 35.0)


def landmarks(joints):
    """Crown and the two soles, as CONVENTIONS.md places them."""
    head, hips = joints[HEAD], joints[HIPS]
    crown = head + np.array([0.0, 0.42 * np.linalg.norm(head - hips), 0.0])
    soles = []
    for ankle, toes in ((LEFT_FOOT, LEFT_TOES), (RIGHT_FOOT, RIGHT_TOES)):
        a, t = joints[ankle], joints[toes]
        soles.append(np.array([a[0], min(a[1] - 0.08, t[1] - 0.02), a[2]]))
    return crown, soles


def points_pose(points):
    """The points as a 21-joint pose array (the rest zero), for the shared projection."""
    pose = np.zeros((21, 6))
    pose[: len(points), :3] = points
    return pose.reshape(-1)


def check(scene_path, trajectory_path):
    scene, trajectory = json.load(open(scene_path)), json.load(open(trajectory_path))
    intr, focal = lens(scene)
    frames = scene["actor"]["frames"]
    worst, differ, cut, compared, on_boundary = 0.0, [], 0, 0, 0
    for t, (camera, metric) in enumerate(zip(trajectory["cameras"], trajectory["metrics"])):
        joints = np.asarray(frames[t], float).reshape(21, 6)[:, :3]
        if joints[HEAD][1] - joints[HIPS][1] < 0.35 or metric.get("headroom") is None:
            continue
        compared += 1
        crown, soles = landmarks(joints)
        u, v, z, on, w, h, _ = visibility.project(points_pose([crown, *soles]), camera, intr, focal, np.float64)
        worst = max(worst, abs(v[0] / h - metric["headroom"]))
        # The edge crosses the body when a sole is below it (or behind the camera).
        crosses = any(z[k] <= 0 or v[k] > h for k in (1, 2))
        uj, vj, zj, _, _, _, _ = visibility.project(np.asarray(frames[t], float), camera, intr, focal, np.float64)
        mine = None
        if crosses:
            for j, name in JOINT_LINES.items():
                if zj[j] > 0 and 0 <= uj[j] <= w and abs(vj[j] - h) < 0.05 * h:
                    mine = name
                    break
        cut += mine is not None
        # Within 1e-4 of the frame height of a threshold float32 and float64 may round either way.
        edges = [abs(vj[j] - h) / h - 0.05 for j in JOINT_LINES if zj[j] > 0] + [(v[k] - h) / h for k in (1, 2)]
        boundary = min(abs(e) for e in edges) < 1e-4
        if mine != metric.get("cut_at"):
            if boundary:
                on_boundary += 1
            else:
                differ.append((t, mine, metric.get("cut_at")))
    print(f"{trajectory_path}: {compared} upright frames; headroom differs by at most {worst:.2e} of the frame height; "
          f"{len(differ)} joint-line verdicts differ ({on_boundary} more within 1e-4 of a threshold); {cut} frames cut at a joint line")
    for t, mine, theirs in differ[:5]:
        print(f"  frame {t}: recomputed {mine}, file {theirs}")
    return worst <= 1e-3 and not differ


def main(args):
    if len(args) < 2 or len(args) % 2:
        print(__doc__)
        return 2
    ok = all([check(args[k], args[k + 1]) for k in range(0, len(args), 2)])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
