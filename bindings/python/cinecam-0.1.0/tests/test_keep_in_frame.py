"""The keep-in-frame guard through the Python bindings."""
from __future__ import annotations

import numpy as np
import pytest

import cinecam


def _scene(repo):
    return cinecam.Scene.load(str(repo / "examples" / "standing_talk.json"))


def test_a_camera_that_lost_the_actor_is_turned_back_and_a_framed_one_is_left(repo):
    with _scene(repo) as scene:
        pose, camera = scene.frames()[0], np.asarray(scene.camera, np.float32)
        lost = camera.copy()
        lost[3] += 40.0
        guarded, (pan, tilt) = cinecam.keep_in_frame(pose, lost, scene.intrinsics)
        assert pan < -5.0 and abs(tilt) < 0.5
        assert np.array_equal(guarded[:3], lost[:3]), "the guard only turns"
        same, turn = cinecam.keep_in_frame(pose, camera, scene.intrinsics)
        assert np.array_equal(same, camera) and turn == (0.0, 0.0)


def test_a_trajectory_is_guarded_into_a_new_array_with_a_report(repo):
    with _scene(repo) as scene:
        frames = scene.frames()[:3]
        cameras = np.tile(np.asarray(scene.camera, np.float32), (3, 1))
        cameras[1, 3] += 40.0
        original = cameras.copy()
        guarded, report = cinecam.keep_in_frame_trajectory(frames, cameras, scene.intrinsics)
        assert np.array_equal(cameras, original), "the input is not changed"
        assert (report.frames, report.corrected_frames) == (3, 1)
        one, (pan, tilt) = cinecam.keep_in_frame(frames[1], cameras[1], scene.intrinsics)
        assert np.array_equal(guarded[1], one) and report.largest_correction_deg == pytest.approx(np.hypot(pan, tilt), abs=1e-4)
        assert np.array_equal(guarded[[0, 2]], original[[0, 2]])


def test_bad_options_and_shapes_are_refused_with_the_place(repo):
    with _scene(repo) as scene:
        pose, camera = scene.frames()[0], scene.camera
        with pytest.raises(cinecam.CinecamError) as e:
            cinecam.keep_in_frame(pose, camera, scene.intrinsics, margin=0.6)
        assert e.value.status == cinecam.Status.INVALID_ARGUMENT and "keep-in-frame options.margin is 0.6" in str(e.value)
        with pytest.raises(ValueError, match="cameras: expected shape"):
            cinecam.keep_in_frame_trajectory(scene.frames()[:3], np.zeros((2, 6)), scene.intrinsics)
