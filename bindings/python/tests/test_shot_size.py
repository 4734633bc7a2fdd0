"""Shot sizes through the Python bindings: frame_shot, measure_framing and ExactAdjustor.adjust_shot."""
from __future__ import annotations

import dataclasses
import json
import subprocess

import numpy as np
import pytest

import cinecam

HEAD = 4  # pose index of the Head joint
SIZES = [s for s in cinecam.ShotSize if s != cinecam.ShotSize.KEEP]  # widest first
UPRIGHT = ["standing_talk", "sitting", "walking_past"]


def _scene(repo, name="standing_talk"):
    return cinecam.Scene.load(str(repo / "examples" / f"{name}.json"))


def _lens(intrinsics, focal_mm):
    return dataclasses.replace(intrinsics, focal_length_mm=focal_mm)


@pytest.mark.parametrize("example", UPRIGHT)
def test_every_size_framed_from_the_rough_camera_measures_back_as_that_size(repo, example):
    with _scene(repo, example) as scene:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        for size in SIZES:
            camera, focal, framing = cinecam.frame_shot(pose, rough, size, intr)
            assert camera.shape == (6,) and camera.dtype == np.float32
            assert focal == intr.focal_length_mm, "no focal range: a dolly, the lens kept"
            assert framing.size == size, f"{size.label} reads as {framing.size}"
            assert cinecam.measure_framing(pose, camera, intr) == framing, "the framing returned is what the camera gives"
            assert framing.cut_at_joint is None, f"{size.label} cuts at joint {framing.cut_at_joint}"
            assert framing.headroom is not None, "an upright actor has headroom"
            by_name, _, _ = cinecam.frame_shot(pose, rough, size.label, intr)
            by_value, _, _ = cinecam.frame_shot(pose, rough, int(size), intr)
            assert np.array_equal(by_name, camera) and np.array_equal(by_value, camera)
        # The wide shots leave the rule's headroom above the crown (CONVENTIONS.md, "Shot sizes").
        assert cinecam.frame_shot(pose, rough, "long", intr)[2].headroom == pytest.approx(0.20, abs=1e-3)
        assert cinecam.frame_shot(pose, rough, "full", intr)[2].headroom == pytest.approx(0.07, abs=1e-3)


@pytest.mark.parametrize("example", UPRIGHT)
def test_a_closer_size_dollies_the_camera_nearer(repo, example):
    with _scene(repo, example) as scene:
        pose = scene.frames()[0]
        head = pose[HEAD, :3]
        distance = [float(np.linalg.norm(cinecam.frame_shot(pose, scene.camera, s, scene.intrinsics)[0][:3] - head))
                    for s in SIZES]
        assert distance == sorted(distance, reverse=True) and len(set(distance)) == len(SIZES), distance
        close_up = distance[SIZES.index(cinecam.ShotSize.CLOSE_UP)]
        full = distance[SIZES.index(cinecam.ShotSize.FULL)]
        assert close_up < 0.5 * full, (close_up, full)


def test_keep_returns_the_camera_unchanged(repo):
    with _scene(repo) as scene:
        pose, rough, intr = scene.frames()[0], np.array(scene.camera, np.float32), scene.intrinsics
        original = rough.copy()
        for keep in ("keep", cinecam.ShotSize.KEEP, 0):
            for focal_range in (None, (18.0, 135.0)):
                camera, focal, framing = cinecam.frame_shot(pose, rough, keep, intr, focal_range_mm=focal_range)
                assert np.array_equal(camera, original) and camera is not rough and focal == intr.focal_length_mm
                assert framing == cinecam.measure_framing(pose, original, intr)
        assert np.array_equal(rough, original), "the input is not changed"


def test_a_focal_range_zooms_and_none_keeps_the_focal_length(repo):
    with _scene(repo) as scene:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        head = pose[HEAD, :3]
        dollied, focal, _ = cinecam.frame_shot(pose, rough, "close-up", intr, focal_range_mm=None)
        assert focal == intr.focal_length_mm
        zoomed, zoom_focal, framing = cinecam.frame_shot(pose, rough, "close-up", intr, focal_range_mm=(18.0, 135.0))
        assert intr.focal_length_mm < zoom_focal <= 135.0, "a close-up from a rough camera zooms in"
        assert framing.size == cinecam.ShotSize.CLOSE_UP
        assert cinecam.measure_framing(pose, zoomed, _lens(intr, zoom_focal)) == framing, "framed with the new lens"
        assert cinecam.measure_framing(pose, zoomed, intr).size != cinecam.ShotSize.CLOSE_UP, "the zoom did part of the work"
        assert np.linalg.norm(zoomed[:3] - head) > np.linalg.norm(dollied[:3] - head), "zooming first means less dolly"
        _, wide_focal, framing = cinecam.frame_shot(pose, rough, "long", intr, focal_range_mm=(18.0, 135.0))
        assert 18.0 <= wide_focal < intr.focal_length_mm and framing.size == cinecam.ShotSize.LONG, "a long shot zooms out"


def test_a_lying_actor_has_no_headroom_and_a_cut_lying_shot_no_size(repo):
    with _scene(repo, "lying") as scene:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        assert cinecam.measure_framing(pose, rough, intr).headroom is None
        _, _, full = cinecam.frame_shot(pose, rough, "full", intr)
        assert full.size == cinecam.ShotSize.FULL and full.headroom is None
        _, _, medium = cinecam.frame_shot(pose, rough, "medium", intr)
        assert medium.size is None


def test_sizes_have_the_c_values_and_the_scene_names():
    assert [int(s) for s in cinecam.ShotSize] == list(range(7))
    assert [s.label for s in cinecam.ShotSize] == ["keep", "long", "full", "medium-long", "medium", "medium-close", "close-up"]
    assert cinecam.ShotSize.parse("medium-close") is cinecam.ShotSize.MEDIUM_CLOSE
    assert cinecam.ShotSize.parse(6) is cinecam.ShotSize.CLOSE_UP


def test_unknown_sizes_bad_ranges_and_impossible_shots_are_refused_with_the_reason(repo):
    with _scene(repo) as scene:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        with pytest.raises(ValueError, match="unknown shot 'extreme-close-up'; expected long, full, medium-long"):
            cinecam.frame_shot(pose, rough, "extreme-close-up", intr)
        for bad in (9, -1):
            with pytest.raises(ValueError, match=f"unknown shot {bad}"):
                cinecam.frame_shot(pose, rough, bad, intr)
        with pytest.raises(cinecam.CinecamError) as e:
            cinecam.frame_shot(pose, rough, "close-up", intr, focal_range_mm=(135.0, 18.0))
        assert e.value.status == cinecam.Status.INVALID_ARGUMENT and "min is larger than max" in str(e.value)
        # A 10 mm lens would have to come nearer than the near clip + 0.15 m.
        with pytest.raises(cinecam.CinecamError) as e:
            cinecam.frame_shot(pose, rough, "close-up", _lens(intr, 10.0))
        assert e.value.status == cinecam.Status.INVALID_ARGUMENT
        assert "close-up shot from this camera needs it" in str(e.value) and "give a focal range" in str(e.value)
        with pytest.raises(ValueError, match="pose: expected shape"):
            cinecam.measure_framing(pose[:20], rough, intr)
        with pytest.raises(ValueError, match="camera: expected shape"):
            cinecam.frame_shot(pose, rough[:5], "full", intr)


# --- ExactAdjustor.adjust_shot: frame to a size, then onto a third, a few passes ---------------------
@pytest.mark.parametrize("example", UPRIGHT)
def test_adjust_shot_gives_every_size_on_a_third_without_a_joint_line_cut(repo, example):
    with _scene(repo, example) as scene, cinecam.ExactAdjustor() as adjustor:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        for size in SIZES:
            for focal_range in (None, (18.0, 135.0)):
                what = f"{example} {size.label} range {focal_range}"
                camera, focal, report = adjustor.adjust_shot(intr, rough, pose, size, focal_range_mm=focal_range)
                assert camera.shape == (6,) and camera.dtype == np.float32
                if focal_range is None:
                    assert focal == intr.focal_length_mm, f"{what}: no focal range, the lens kept"
                else:
                    assert 18.0 <= focal <= 135.0, f"{what}: {focal} mm"
                lens = _lens(intr, focal)
                framing = cinecam.measure_framing(pose, camera, lens)
                assert framing.size == size, f"{what} reads as {framing.size}"
                assert framing.cut_at_joint is None, f"{what} cuts at joint {framing.cut_at_joint}"
                assert report.solved and 0.0 <= report.rotsft_after_px <= 1.0, (what, report)
                assert cinecam.evaluate_composition(lens, camera, pose).rotsft_px <= 1.0, f"{what}: on a third"
            by_name = adjustor.adjust_shot(intr, rough, pose, size.label)
            by_value = adjustor.adjust_shot(intr, rough, pose, int(size))
            by_enum = adjustor.adjust_shot(intr, rough, pose, size)
            assert np.array_equal(by_name[0], by_enum[0]) and np.array_equal(by_value[0], by_enum[0])
            assert by_name[1:] == by_enum[1:] == by_value[1:]


def test_adjust_shot_keep_is_adjust_and_with_a_range_adjust_zoom(repo):
    with _scene(repo, "walking_past") as scene, cinecam.ExactAdjustor() as adjustor:
        pose, rough, intr = scene.frames()[0], np.array(scene.camera, np.float32), scene.intrinsics
        original = rough.copy()
        adjusted, report = adjustor.adjust(intr, rough, pose)
        zoomed, zoom_focal, zoom_report = adjustor.adjust_zoom(intr, rough, pose, (18.0, 135.0))
        for keep in ("keep", cinecam.ShotSize.KEEP, 0):
            camera, focal, r = adjustor.adjust_shot(intr, rough, pose, keep)
            assert np.array_equal(camera, adjusted) and focal == intr.focal_length_mm and r == report
            camera, focal, r = adjustor.adjust_shot(intr, rough, pose, keep, focal_range_mm=(18.0, 135.0))
            assert np.array_equal(camera, zoomed) and focal == zoom_focal and r == zoom_report
        assert np.array_equal(rough, original), "the input is not changed"


def test_adjust_shot_zooms_a_close_up_from_far_away_and_keeps_the_camera_where_it_is(repo):
    # walking_past's rough camera is 5.7 m from the head: a close-up needs a long lens or a dolly.
    with _scene(repo, "walking_past") as scene, cinecam.ExactAdjustor() as adjustor:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        head = pose[HEAD, :3]
        far = float(np.linalg.norm(rough[:3] - head))
        dollied, focal, _ = adjustor.adjust_shot(intr, rough, pose, "close-up")
        near = float(np.linalg.norm(dollied[:3] - head))
        assert focal == intr.focal_length_mm and near < 0.3 * far, "no range: a dolly, the lens kept"

        zoomed, zoom_focal, report = adjustor.adjust_shot(intr, rough, pose, "close-up", focal_range_mm=(18.0, 300.0))
        assert intr.focal_length_mm < zoom_focal <= 300.0, f"a close-up from far away zooms in: {zoom_focal} mm"
        np.testing.assert_allclose(zoomed[:3], rough[:3], atol=1e-5, err_msg="the zoom did it all: the camera stays put")
        assert report.solved and report.adjdis_m < 1e-4
        assert cinecam.measure_framing(pose, zoomed, _lens(intr, zoom_focal)).size == cinecam.ShotSize.CLOSE_UP
        assert cinecam.measure_framing(pose, zoomed, intr).size != cinecam.ShotSize.CLOSE_UP, "the zoom did the work"

        # A range too short for it zooms to its end and dollies for the rest.
        part, part_focal, _ = adjustor.adjust_shot(intr, rough, pose, "close-up", focal_range_mm=(18.0, 135.0))
        assert 120.0 < part_focal <= 135.0, part_focal
        assert near < float(np.linalg.norm(part[:3] - head)) < far, "zooming first leaves less to dolly"
        assert cinecam.measure_framing(pose, part, _lens(intr, part_focal)).size == cinecam.ShotSize.CLOSE_UP


@pytest.mark.parametrize("example", ["standing_talk", "walking_past"])
@pytest.mark.parametrize("size", ["medium", "close-up"])
@pytest.mark.parametrize("focal_range", [None, (18.0, 135.0)])
def test_adjust_shot_matches_the_cli(repo, target, example, size, focal_range):
    """`cinecam adjust --shot` is this call (cinecam_exact_adjust_shot's doc comment). The CLI's "before"
    block is the scene's camera; the report's RoTSft before is the last adjustment's own, so only the
    result is compared."""
    args = [str(target / "cinecam"), "adjust", str(repo / "examples" / f"{example}.json"), "--json", "--shot", size]
    if focal_range is not None:
        args += ["--focal-range", ",".join(str(v) for v in focal_range)]
    cli = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    with _scene(repo, example) as scene, cinecam.ExactAdjustor() as adjustor:
        camera, focal, report = adjustor.adjust_shot(scene.intrinsics, scene.camera, scene.frames()[0], size,
                                                     focal_range_mm=focal_range)
    np.testing.assert_allclose(camera, cli["after"]["camera"], atol=1e-4)
    assert focal == pytest.approx(cli["after"]["focal_length_mm"], abs=1e-4)
    assert report.solved == cli["solved"]
    assert report.rotsft_after_px == pytest.approx(cli["after"]["rotsft_px"], abs=1e-3)
    assert cli["shot"]["size"] == size


def test_adjust_shot_refuses_unknown_sizes_bad_ranges_and_impossible_shots_with_the_reason(repo):
    with _scene(repo, "walking_past") as scene:
        pose, rough, intr = scene.frames()[0], scene.camera, scene.intrinsics
        adjustor = cinecam.ExactAdjustor()
        with pytest.raises(ValueError, match="unknown shot 'extreme-close-up'; expected long, full, medium-long"):
            adjustor.adjust_shot(intr, rough, pose, "extreme-close-up")
        for bad in (9, -1):
            with pytest.raises(ValueError, match=f"unknown shot {bad}"):
                adjustor.adjust_shot(intr, rough, pose, bad)
        with pytest.raises(cinecam.CinecamError) as e:
            adjustor.adjust_shot(intr, rough, pose, "close-up", focal_range_mm=(135.0, 18.0))
        assert e.value.status == cinecam.Status.INVALID_ARGUMENT and "min is larger than max" in str(e.value)
        assert "cinecam_exact_adjust_shot" in e.value.native_message
        # A 10 mm lens would have to come nearer than the near clip + 0.15 m.
        with pytest.raises(cinecam.CinecamError) as e:
            adjustor.adjust_shot(_lens(intr, 10.0), rough, pose, "close-up")
        assert e.value.status == cinecam.Status.INVALID_ARGUMENT
        assert "close-up shot from this camera needs it" in str(e.value) and "give a focal range" in str(e.value)
        with pytest.raises(ValueError, match="pose: expected shape"):
            adjustor.adjust_shot(intr, rough, pose[:20], "full")
        with pytest.raises(ValueError, match="camera: expected shape"):
            adjustor.adjust_shot(intr, rough[:5], pose, "full")
        adjustor.close()
        with pytest.raises(ValueError, match="ExactAdjustor is closed"):
            adjustor.adjust_shot(intr, rough, pose, "full")
