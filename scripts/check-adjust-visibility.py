#!/usr/bin/env python3
"""Recomputes, independently of cinecam and in float64 and float32, whether the cameras an
`cinecam eval adjust --json FILE` run returned change any joint's visibility, and how far their
joints are from the frame edges and the near clip (issue 15: a float32 host must see the shot
cinecam promised). Needs numpy. Usage:

    python3 scripts/check-adjust-visibility.py FILE.json

For each exact adjustor in the file (its cases carry a `method`), per precision:
- changed: returned cameras whose visibility differs from the start camera's (both computed in
  that precision), and, of those, the ones that are not the start camera itself;
- disagree: returned cameras whose visibility in that precision differs from cinecam's start
  visibility (`before_visible`, cinecam's float32 composition);
- the smallest edge margin (px) and near-clip margin (m) over partial results that turned, and
  over every returned camera other than the start (the guarantee: >= 0.5 px and >= 1 mm).
Then, per exact adjustor, the unsolved cases (RoTSft > 1 px or visibility changed): how many show
at most 3 joints, have their body centre within 200 px of a frame edge, or start with a trailing
cut (`trailing_cut` in the file).
Exits 1 if any returned camera other than the start changes visibility in either precision.
Projection as docs/CONVENTIONS.md: R = Ry(yaw) Rx(pitch) Rz(roll), camera = R^T (p - c),
u = W/2 + f_px x/z, v = H/2 - f_px y/z, on frame when z > near and (u, v) in [0, W] x [0, H].
"""
import json
import sys

import numpy as np


def rotation(yaw, pitch, roll, dt):
    y, p, r = (np.radians(dt(a)) for a in (yaw, pitch, roll))
    cy, sy, cp, sp, cr, sr = np.cos(y), np.sin(y), np.cos(p), np.sin(p), np.cos(r), np.sin(r)
    one, zero = dt(1), dt(0)
    ry = np.array([[cy, zero, sy], [zero, one, zero], [-sy, zero, cy]], dt)
    rx = np.array([[one, zero, zero], [zero, cp, -sp], [zero, sp, cp]], dt)
    rz = np.array([[cr, -sr, zero], [sr, cr, zero], [zero, zero, one]], dt)
    return ry @ rx @ rz


def gate_width_mm(i):
    sw, sh, w, h, fit = i["sensor_width_mm"], i["sensor_height_mm"], i["width_px"], i["height_px"], i["gate_fit"]
    aspect, sensor = w / h, sw / sh
    fit_width = {0: False, 1: True, 2: sensor <= aspect, 3: sensor >= aspect}[fit]
    return sw if fit_width else sh * aspect


def project(pose, camera, intr, focal, dt):
    joints = np.asarray(pose, dt).reshape(21, 6)[:, :3]
    cam = np.asarray(camera, dt)
    x = (joints - cam[:3]) @ rotation(cam[3], cam[4], cam[5], dt)  # rows: R^T (p - c)
    f_px = dt(focal) * dt(intr["width_px"]) / dt(gate_width_mm(intr))
    w, h = dt(intr["width_px"]), dt(intr["height_px"])
    z = x[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(z > 0, w / dt(2) + f_px * x[:, 0] / z, dt(0))
        v = np.where(z > 0, h / dt(2) - f_px * x[:, 1] / z, dt(0))
    near = dt(intr["near_clip_m"])
    on = (z > near) & (u >= 0) & (u <= w) & (v >= 0) & (v <= h)
    return u, v, z, on, w, h, near


def margins(pose, camera, intr, focal, shown, dt, behind=1e-3):
    """(edge px, near m) as adjust::visibility_margins computes them."""
    u, v, z, _, w, h, near = project(pose, camera, intr, focal, dt)
    edge, depth = np.inf, np.inf
    for j in range(21):
        if shown[j]:
            inside = min(u[j], w - u[j], v[j], h - v[j]) if z[j] > 0 else -np.inf
            edge, depth = min(edge, float(inside)), min(depth, float(z[j] - near))
        elif near - z[j] >= behind:
            depth = min(depth, float(near - z[j]))
        else:
            outside = max(-u[j], u[j] - w, -v[j], v[j] - h) if z[j] > 0 else -np.inf
            edge = min(edge, float(outside))
    return edge, depth


def centre_edge_px(case, sigma=0.35):
    """Distance of the start's body centre (docs/CONVENTIONS.md: shown joints weighted by their
    distance to the Spine, sigma 0.35 m) from the nearest frame edge, pixels."""
    intr = case["intrinsics"]
    joints = np.asarray(case["pose"], np.float64).reshape(21, 6)[:, :3]
    w = np.exp(-((joints - joints[1]) ** 2).sum(1) / (2 * sigma**2)) * np.array(case["before_visible"])
    u, v, *_ = project(case["pose"], case["camera"], intr, intr["focal_length_mm"], np.float64)
    cu, cv = float((u * w).sum() / w.sum()), float((v * w).sum() / w.sum())
    return min(cu, intr["width_px"] - cu, cv, intr["height_px"] - cv)


def main(path):
    data = json.load(open(path))
    cases = data["cases"]
    names = [a["name"] for a in data["adjustors"]]
    exact = [n for n in names if any(c["adjustors"][n].get("method") for c in cases)]
    bad = 0
    print(f"{path}: {len(cases)} cases")
    print("| adjustor | precision | starts whose visibility differs from cinecam's | changed (other than the start) | disagree with cinecam's start | min edge px, partial turned | min edge px, any moved | min near m, any moved |")
    print("|---|---|---|---|---|---|---|---|")
    for name in exact:
        for dt in (np.float64, np.float32):
            starts = changed = changed_moved = disagree = 0
            min_partial, min_moved, min_near = np.inf, np.inf, np.inf
            for c in cases:
                a = c["adjustors"][name]
                intr, shown = c["intrinsics"], np.array(c["before_visible"])
                start = project(c["pose"], c["camera"], intr, intr["focal_length_mm"], dt)[3]
                after = project(c["pose"], a["camera_after"], intr, a["focal_mm_after"], dt)[3]
                starts += int((start != shown).any())
                if (after != start).any():
                    changed += 1
                    changed_moved += int(not a["kept_start"])
                disagree += int((after != shown).any())
                if not a["kept_start"]:
                    edge, near = margins(c["pose"], a["camera_after"], intr, a["focal_mm_after"], shown, dt)
                    min_moved, min_near = min(min_moved, edge), min(min_near, near)
                    if a["method"] == "partial":
                        min_partial = min(min_partial, edge)
            bad += changed_moved
            print(f"| {name} | {np.dtype(dt).name} | {starts} | {changed} ({changed_moved}) | {disagree} | {min_partial:.3f} | {min_moved:.3f} | {min_near:.4f} |")
    print()
    print("| adjustor | unsolved | of them: <= 3 joints shown | body centre < 200 px from an edge | trailing cut |")
    print("|---|---|---|---|---|")
    for name in exact:
        unsolved = [c for c in cases if not (c["adjustors"][name]["after_px"] <= 1 and c["adjustors"][name]["visibility_kept"])]
        few = sum(1 for c in unsolved if sum(c["before_visible"]) <= 3)
        near_edge = sum(1 for c in unsolved if centre_edge_px(c) < 200)
        trailing = sum(1 for c in unsolved if c["trailing_cut"])
        print(f"| {name} | {len(unsolved)} | {few} | {near_edge} | {trailing} |")
    if bad:
        print(f"FAIL: {bad} returned cameras other than the start change a joint's visibility")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
