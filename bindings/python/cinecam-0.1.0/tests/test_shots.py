"""Whole shots and G live through the Python binding: BVH import (an inline BVH written here, the
bindings/testdata/walk.bvh file it matches, and a real take where ../shared/mocap is present), the
director on arrays (deterministic per seed), a scene's screenplay by G and by the director, and
GeneratorLiveStream at a host rate other than G's own."""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import cinecam
from cinecam import CinecamError, DirectorStyle, Generator, GeneratorLiveStream, Scene, Status

NAMES = ["Hips", "Spine", "Chest", "Neck", "Head", "LeftShoulder", "LeftUpperArm", "LeftLowerArm", "LeftHand",
         "RightShoulder", "RightUpperArm", "RightLowerArm", "RightHand", "LeftUpperLeg", "LeftLowerLeg", "LeftFoot",
         "LeftToes", "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes"]
PARENTS = [None, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19]
OFFSETS = [(0, .97, 0), (0, .10, 0), (0, .15, 0), (0, .22, 0), (0, .10, 0), (-.04, .17, 0), (-.14, 0, 0), (-.28, 0, 0),
           (-.25, 0, 0), (.04, .17, 0), (.14, 0, 0), (.28, 0, 0), (.25, 0, 0), (-.09, -.06, 0), (0, -.42, 0),
           (0, -.41, 0), (0, -.06, .13), (.09, -.06, 0), (0, -.42, 0), (0, -.41, 0), (0, -.06, .13)]


def _num(v: float) -> str:
    s = f"{v:.4g}"
    return "0" if s in ("-0", "0") else s


def walk_bvh(frames: int = 40) -> str:
    """A Unity-named BVH in cm (right-handed, left at +X): a walk along +Z, legs swinging, arms down."""
    out = ["HIERARCHY"]

    def joint(j: int, depth: int) -> None:
        pad = "  " * depth
        channels = "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation" if j == 0 else "3 Zrotation Xrotation Yrotation"
        o = (0, 0, 0) if j == 0 else (-OFFSETS[j][0] * 100, OFFSETS[j][1] * 100, OFFSETS[j][2] * 100)
        out.extend([f"{pad}{'ROOT' if j == 0 else 'JOINT'} {NAMES[j]}", pad + "{",
                    f"{pad}  OFFSET {_num(o[0])} {_num(o[1])} {_num(o[2])}", f"{pad}  CHANNELS {channels}"])
        children = [c for c in range(21) if PARENTS[c] == j]
        for c in children:
            joint(c, depth + 1)
        if not children:
            tip = "0 -6 13" if j in (15, 19) else "0 5 0"
            out.extend([f"{pad}  End Site", pad + "  {", f"{pad}    OFFSET {tip}", pad + "  }"])
        out.append(pad + "}")

    joint(0, 0)
    out.extend(["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"])
    for t in range(frames):
        angles = [[0.0, 0.0, 0.0] for _ in range(21)]
        swing = 25 * math.sin(t * 0.3)
        angles[13], angles[17], angles[6], angles[10] = [0, swing, 0], [0, -swing, 0], [-80, 0, 0], [80, 0, 0]
        row = [0, 97, t * 3.4] + [v for a in angles for v in a]
        out.append(" ".join(_num(v) for v in row))
    return "\n".join(out) + "\n"


@pytest.fixture(scope="module")
def g() -> Generator:
    return Generator(Path(os.environ["CINECAM_TEST_WEIGHTS"]) / "g.safetensors")


@pytest.fixture(scope="module")
def psi() -> cinecam.Adjustor:
    return cinecam.Adjustor(Path(os.environ["CINECAM_TEST_WEIGHTS"]) / "psi.safetensors")


@pytest.fixture(scope="module")
def walking(repo):
    return Scene.load(repo / "examples" / "walking_past.json")


def test_bvh_imports_from_text_bytes_and_paths(repo):
    text = walk_bvh()
    path = repo / "bindings" / "testdata" / "walk.bvh"
    assert path.read_text() == text, "bindings/testdata/walk.bvh is what walk_bvh() writes"
    scenes = [Scene.from_bvh(text), Scene.from_bvh(text.encode()), Scene.from_bvh(path), Scene.from_bvh(str(path)),
              cinecam.load_bvh(path)]
    for s in scenes:
        assert s.frame_count == 40 and s.fps == 30.0
        assert np.array_equal(s.frames(), scenes[0].frames())
    frames = scenes[0].frames()
    assert abs(frames[0, :, 1].min()) < 0.05, "the floor at y = 0"
    assert frames[-1, 0, 2] - frames[0, 0, 2] == pytest.approx(39 * 0.034, abs=1e-3), "walks 3.4 cm a frame along +Z"
    assert np.isfinite(scenes[0].camera).all()
    at60 = Scene.from_bvh(text, fps=60)
    assert at60.fps == 60.0 and 77 <= at60.frame_count <= 79


def test_malformed_bvh_names_the_line():
    with pytest.raises(CinecamError) as e:
        Scene.from_bvh(b"HIERARCHY\nROOT")
    assert e.value.status == Status.PARSE_ERROR and "line" in e.value.native_message
    with pytest.raises(CinecamError) as e:  # parses, but no rig map knows a two-joint skeleton
        Scene.from_bvh("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
                       " End Site\n {\n  OFFSET 0 10 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n0 90 0\n")
    assert "cinecam_scene_from_bvh" in e.value.native_message
    with pytest.raises(FileNotFoundError):
        cinecam.load_bvh("/no/such/file.bvh")


def test_real_mocap_where_present(repo, g):
    path = repo.parent / "shared" / "mocap" / "cmu" / "07" / "07_01.bvh"
    if not path.is_file():
        pytest.skip(f"{path} not present")
    scene = cinecam.load_bvh(path)
    assert scene.frame_count > 30
    assert np.isfinite(scene.direct(style=DirectorStyle.HANDHELD, seed=1)).all()
    assert scene.generate(g).shape == (scene.frame_count, 6)


def test_director_is_deterministic_per_seed_and_checks_inputs():
    scene = Scene.from_bvh(walk_bvh())
    m = scene.frames()
    a = cinecam.direct(m, 1.4, scene.camera, DirectorStyle.HANDHELD, seed=7, intrinsics=scene.intrinsics)
    b = cinecam.direct(m.reshape(-1, 126), 1.4, scene.camera, DirectorStyle.HANDHELD, seed=7, intrinsics=scene.intrinsics)
    c = cinecam.direct(m, 1.4, scene.camera, DirectorStyle.HANDHELD, seed=8, intrinsics=scene.intrinsics)
    assert a.shape == (40, 6) and np.isfinite(a).all()
    assert np.array_equal(a.view(np.uint32), b.view(np.uint32))
    assert not np.array_equal(a, c), "another seed moves the handheld camera"
    assert np.array_equal(cinecam.direct(m, np.full(40, 1.4), scene.camera, DirectorStyle.HANDHELD, seed=7,
                                         intrinsics=scene.intrinsics), a)
    with pytest.raises(CinecamError) as e:
        cinecam.direct(m, 1.0, scene.camera, 9)
    assert e.value.status == Status.INVALID_ARGUMENT and "style" in e.value.native_message
    with pytest.raises(ValueError):
        cinecam.direct(m, np.ones(3), scene.camera)
    with pytest.raises(ValueError):
        cinecam.direct(m, 1.0, scene.camera[:5])


def test_scenes_are_shot_whole_by_g_and_by_the_director(walking, g, psi):
    for scene in (walking, Scene.from_bvh(walk_bvh())):
        by_g = scene.generate(g, psi, seed=3)
        assert by_g.shape == (scene.frame_count, 6) and np.isfinite(by_g).all()
        assert np.array_equal(by_g, scene.generate(g, psi, seed=3))
        assert scene.generate(g).shape == (scene.frame_count, 6)
        by_director = scene.direct(seed=3)
        assert by_director.shape == (scene.frame_count, 6) and np.isfinite(by_director).all()
        assert np.array_equal(by_director, scene.direct(None, DirectorStyle.STEADY, 3))
        assert scene.direct(psi, DirectorStyle.CRANE, 1).shape == (scene.frame_count, 6)
    with pytest.raises(CinecamError) as e:
        walking.direct(style=6)
    assert e.value.status == Status.INVALID_ARGUMENT
    with pytest.raises(TypeError):
        walking.generate(psi)


def test_generator_live_stream_agrees_across_frame_rates(walking, g):
    frames = walking.frames()
    at30 = g.live_stream(walking.camera, 1.2, seed=4)
    at60 = GeneratorLiveStream(g, walking.camera, 1.2, seed=4)
    assert at30.latency == pytest.approx(1 / 30, abs=1e-15)
    for t in range(90):
        a = at30.push(frames[t], 1 / 30)
        if t > 0:
            at60.push(frames[t - 1], 1 / 60)  # the frame in between holds the pose
        b = at60.push(frames[t], 1 / 60)
        assert np.abs(a[:3] - b[:3]).max() < 0.01, f"position within 1 cm at frame {t}"
        assert np.abs(a[3:] - b[3:]).max() < 0.1, f"angles within 0.1° at frame {t}"
    with pytest.raises(CinecamError) as e:
        at60.push(frames[90], float("nan"))
    assert e.value.status == Status.NON_FINITE
    at30.reset()
    replay = np.array([at30.push(frames[t], 1 / 30) for t in range(30)])
    at30.reset()
    assert np.array_equal(replay, np.array([at30.push(frames[t], 1 / 30) for t in range(30)]))
    at30.reset(walking.camera)
    with pytest.raises(CinecamError) as e:
        GeneratorLiveStream(g, walking.camera, -1.0)
    assert e.value.status == Status.INVALID_ARGUMENT
    with pytest.raises(TypeError):
        GeneratorLiveStream(None, walking.camera)  # type: ignore[arg-type]
