"""The live loop through the Python binding: scrub-exact trajectory sampling, baking, and the
director stream at host frame rates other than its own."""
from __future__ import annotations

import numpy as np
import pytest

import cinecam
from cinecam import CinecamError, DirectorStream, DirectorStyle, Scene, Status, Trajectory


@pytest.fixture(scope="module")
def walking(repo):
    return Scene.load(repo / "examples" / "walking_past.json")


def turn(frames: int = 30) -> np.ndarray:
    """A dolly and pan through yaw 180° at 30 fps."""
    t = np.arange(frames, dtype=np.float32)
    return np.stack([0.1 * t, np.full_like(t, 1.6), 0 * t, 150 + 2 * t, 5 + 0 * t, 0 * t], axis=1)


def test_trajectory_samples_are_the_same_bits_in_any_order():
    traj = Trajectory(turn(), 30.0)
    assert traj.duration == pytest.approx(29 / 30, abs=1e-12)
    times = np.linspace(-0.2, traj.duration + 0.2, 400)
    forwards = np.array([traj.sample(t) for t in times])
    backwards = np.array([traj.sample(t) for t in times[::-1]])[::-1]
    assert np.array_equal(forwards.view(np.uint32), backwards.view(np.uint32))
    rng = np.random.default_rng(5)
    for k in rng.integers(0, len(times), 500):
        assert np.array_equal(traj.sample(times[k]).view(np.uint32), forwards[k].view(np.uint32))
    # Through the seam continuously (no lerp back through 0°), and held outside the range.
    assert traj.sample(0.5)[3] == pytest.approx(180.0, abs=0.01)
    assert np.array_equal(traj.sample(-1.0), traj.sample(0.0))
    with pytest.raises(CinecamError) as e:
        traj.sample(float("nan"))
    assert e.value.status == Status.NON_FINITE


def test_baking_keeps_few_keys_that_reproduce_the_samples():
    traj = Trajectory(turn(), 30.0)
    keys = traj.bake(60.0)
    assert keys.shape[1] == cinecam.BAKED_KEY_FLOATS
    assert 2 <= len(keys) < 30
    assert keys[0, 0] == 0.0 and keys[-1, 0] == pytest.approx(traj.duration, abs=1e-5)
    # Hermite per channel between the keys (what Unity's AnimationCurve does) at every 60 Hz sample.
    for t in np.arange(0, traj.duration, 1 / 60):
        i = min(np.searchsorted(keys[:, 0], t, side="right") - 1, len(keys) - 2)
        a, b = keys[i].astype(np.float64), keys[i + 1].astype(np.float64)
        h = b[0] - a[0]
        s = (t - a[0]) / h
        v = (a[1:7] * (2 * s**3 - 3 * s**2 + 1) + a[7:] * h * (s**3 - 2 * s**2 + s)
             + b[1:7] * (-2 * s**3 + 3 * s**2) + b[7:] * h * (s**3 - s**2))
        want = traj.sample(t)
        assert np.linalg.norm(v[:3] - want[:3]) < 0.001 + 1e-5
        assert np.abs(v[3:] - want[3:]).max() < 0.05 + 1e-3  # pure yaw: the angle error is the yaw error


def host_pose(frames: np.ndarray, t: float) -> np.ndarray:
    """What a host's animation shows at time t: the 30 fps clip interpolated (enough for positions)."""
    f = min(max(t * 30.0, 0.0), len(frames) - 1.0)
    i = min(int(f), len(frames) - 2)
    w = np.float32(f - i)
    return frames[i] + w * (frames[i + 1] - frames[i])


@pytest.mark.parametrize("fps", [24.0, 60.0, 144.0])
def test_stream_at_other_host_rates_matches_30_fps_at_shared_times(walking, fps):
    frames = walking.frames()[:150]
    ref = DirectorStream(walking.intrinsics, walking.camera, 1.3, DirectorStyle.HANDHELD, seed=2)
    host = DirectorStream(walking.intrinsics, walking.camera, 1.3, DirectorStyle.HANDHELD, seed=2)
    assert ref.latency == pytest.approx(1 / 30)
    at30 = [ref.push(frames[k], 1 / 30) for k in range(len(frames))]
    n = int(4.8 * fps)  # 4.8 s of host frames
    outs = [host.push(host_pose(frames, k / fps), 1 / fps) for k in range(n)]
    shared = [(k, round(k * 30 / fps)) for k in range(n) if abs(k * 30 / fps - round(k * 30 / fps)) < 1e-9]
    assert len(shared) >= 20
    for k, j in shared:
        a, b = outs[k], at30[j]
        assert np.linalg.norm(a[:3] - b[:3]) < 0.01, (fps, k)
        assert np.abs(a[3:] - b[3:]).max() < 0.1, (fps, k)


def test_stream_frame_time_rules(walking):
    frames = walking.frames()
    s = DirectorStream(walking.intrinsics, walking.camera, 1.0)
    first = s.push(frames[0], 1 / 60)
    last = s.push(frames[1], 1 / 30)
    for bad, status in [(float("nan"), Status.NON_FINITE), (-0.01, Status.INVALID_ARGUMENT)]:
        with pytest.raises(CinecamError) as e:
            s.push(frames[2], bad)
        assert e.value.status == status and "dt" in e.value.native_message
    assert np.array_equal(s.push(frames[2], 0.0), last)  # a paused frame: the same camera
    s.reset()
    assert np.array_equal(s.push(frames[0], 1 / 60), first)  # a new shot from the creation camera
    s.close()
    with pytest.raises(ValueError):
        s.push(frames[0], 1 / 60)
