"""The Python API against the real cdylib and the CLI."""
from __future__ import annotations

import gc
import json
import subprocess
import threading

import numpy as np
import pytest

import cinecam
from cinecam import CinecamError, ExactAdjustor, Intrinsics, Scene, Status

from conftest import EXAMPLES


def test_version_and_abi(repo):
    assert cinecam.version().startswith("0.")
    assert cinecam.__version__ == cinecam.version(), "the package and the library it loads are one release"
    pyproject = (repo / "bindings" / "python" / "pyproject.toml").read_text()
    assert f'version = "{cinecam.__version__}"' in pyproject
    assert cinecam.abi_version() == cinecam._native.CINECAM_ABI_VERSION
    cinecam.check_abi()


def test_intrinsics_defaults_match_the_library():
    assert Intrinsics.default() == Intrinsics()
    v, h = Intrinsics().fov()
    assert v == pytest.approx(32.27, abs=0.01) and h > v


@pytest.mark.parametrize("name", EXAMPLES)
def test_adjust_matches_the_cli(name, repo, target):
    cli = json.loads(subprocess.run([str(target / "cinecam"), "adjust", str(repo / "examples" / f"{name}.json"), "--json"],
                                    check=True, capture_output=True, text=True).stdout)
    with Scene.load(repo / "examples" / f"{name}.json") as scene, ExactAdjustor() as adjustor:
        # The examples name a shot size: the CLI frames it and adjusts (shot_size::frame_and_adjust),
        # which is the adjustor's adjust_shot; RoTSft before and AdjDis are against the scene's camera.
        pose = scene.frames()[0]
        camera, focal, report = adjustor.adjust_shot(scene.intrinsics, scene.camera, pose, cli["shot"]["requested"])
        before = cinecam.evaluate_composition(scene.intrinsics, scene.camera, pose)
        assert focal == scene.intrinsics.focal_length_mm
        assert cinecam.measure_framing(pose, camera, intrinsics=scene.intrinsics).size.label == cli["shot"]["size"]
    np.testing.assert_allclose(camera, cli["after"]["camera"], atol=1e-4)
    assert report.solved == cli["solved"]
    assert before.rotsft_px == pytest.approx(cli["before"]["rotsft_px"], abs=1e-3)
    assert report.rotsft_after_px == pytest.approx(cli["after"]["rotsft_px"], abs=1e-3)
    assert report.visacc_pct == pytest.approx(cli["after"]["visacc_pct"])
    assert float(np.linalg.norm(np.asarray(camera[:3]) - np.asarray(scene.camera[:3]))) == pytest.approx(cli["after"]["adjdis_m"], abs=1e-4)
    assert report.aesthetic_loss == pytest.approx(cli["aesthetic_loss_after"]["l_aes"], abs=1e-5)


def test_exact_adjust_zoom_matches_the_cli_and_only_zooms_when_it_must(repo, target):
    scene_path = repo / "bindings" / "testdata" / "close_up.json"  # a trailing-cut close-up at 85 mm
    cli = json.loads(subprocess.run([str(target / "cinecam"), "adjust", str(scene_path), "--json", "--focal-range", "18,135"],
                                    check=True, capture_output=True, text=True).stdout)
    with Scene.load(scene_path) as scene, ExactAdjustor() as adjustor:
        pose = scene.frames()[0]
        camera, focal, report = adjustor.adjust_zoom(scene.intrinsics, scene.camera, pose, (18, 135))
        assert report.method == cinecam.AdjustMethod.ZOOM and report.solved and report.adjdis_m == 0.0
        assert 85.0 < focal <= 135.0 and focal == pytest.approx(cli["after"]["focal_length_mm"], abs=1e-3)
        np.testing.assert_allclose(camera, cli["after"]["camera"], atol=1e-4)
        # The zoomed camera through its own lens: on the third, every joint's visibility kept.
        before = cinecam.evaluate_composition(scene.intrinsics, scene.camera, pose)
        after = cinecam.evaluate_composition(Intrinsics(focal_length_mm=focal), camera, pose)
        np.testing.assert_array_equal(after.visible, before.visible)
        assert after.rotsft_px <= 0.5
        # Without zoom the shot cannot be solved; with a range it need not use, the lens stays.
        _, plain = adjustor.adjust(scene.intrinsics, scene.camera, pose)
        assert not plain.solved and plain.method == cinecam.AdjustMethod.PARTIAL
        _, focal, short = adjustor.adjust_zoom(scene.intrinsics, scene.camera, pose, (18, 86))
        assert focal == 85.0 and not short.solved
    with Scene.load(repo / "examples" / "standing_talk.json") as scene, ExactAdjustor() as adjustor:
        expected, _ = adjustor.adjust(scene.intrinsics, scene.camera, scene.frames()[0])
        camera, focal, report = adjustor.adjust_zoom(scene.intrinsics, scene.camera, scene.frames()[0], (18, 135))
        np.testing.assert_array_equal(camera, expected)
        assert focal == scene.intrinsics.focal_length_mm and report.method == cinecam.AdjustMethod.PAN_TILT
        for bad, what in [((135, 18), "min is larger than max"), ((0, 50), "within 1..=2000 mm"), ((float("nan"), 50), "finite")]:
            with pytest.raises(CinecamError) as e:
                adjustor.adjust_zoom(scene.intrinsics, scene.camera, scene.frames()[0], bad)
            assert e.value.status == Status.INVALID_ARGUMENT and what in e.value.native_message
            assert "cinecam_exact_adjust_zoom: the focal range [focal_min_mm, focal_max_mm]" in e.value.native_message


def test_any_dtype_and_layout_is_converted(repo):
    with Scene.load(repo / "examples" / "sitting.json") as scene, ExactAdjustor() as adjustor:
        pose = scene.frames()[3]
        expected, _ = adjustor.adjust(scene.intrinsics, scene.camera, pose)
        fortran = np.asfortranarray(pose.astype(np.float64))
        strided = np.repeat(pose.reshape(-1), 2)[::2]  # a non-contiguous (126,) view
        for camera, p in [(scene.camera.tolist(), fortran), (scene.camera.astype(np.float64), strided)]:
            got, _ = adjustor.adjust(scene.intrinsics, camera, p)
            np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("camera, pose, what", [
    (np.zeros(5), np.zeros((21, 6)), "camera: expected shape (6)"),
    (np.zeros(6), np.zeros((20, 6)), "pose: expected shape (21, 6) or (126)"),
    (np.zeros((1, 6)), np.zeros(126), "camera"),
])
def test_shapes_are_checked_before_the_call(camera, pose, what):
    with ExactAdjustor() as adjustor, pytest.raises(ValueError, match=what.replace("(", r"\(").replace(")", r"\)")):
        adjustor.adjust(Intrinsics(), camera, pose)


def test_native_errors_carry_status_and_message(repo):
    with pytest.raises(CinecamError) as e:
        Scene.from_json('{"format": ')
    assert e.value.status == Status.PARSE_ERROR and "line 1" in e.value.native_message
    with pytest.raises(CinecamError) as e:
        Intrinsics(focal_length_mm=0).fov()
    assert e.value.status == Status.INVALID_ARGUMENT and "focal_length_mm" in str(e.value)
    with pytest.raises(CinecamError) as e:
        ExactAdjustor(cinecam.AdjustOptions(-1, 0.35, 2, 0.05, 0.25))
    assert e.value.status == Status.INVALID_ARGUMENT
    with Scene.load(repo / "examples" / "standing_talk.json") as scene, ExactAdjustor() as adjustor:
        pose = scene.frames()[0]
        with pytest.raises(CinecamError) as e:
            adjustor.adjust(scene.intrinsics, [0, 1, 50, 0, 0, 0], pose)
        assert e.value.status == Status.NO_JOINT_ON_FRAME
        pose[3, 1] = np.nan
        with pytest.raises(CinecamError) as e:
            cinecam.evaluate_composition(scene.intrinsics, scene.camera, pose)
        assert e.value.status == Status.NON_FINITE and "pose[3] (Neck)[1] (y)" in e.value.native_message
        with pytest.raises(ValueError, match="cameras"):
            scene.trajectory_json(np.zeros((3, 6)))


def test_projection_agrees_with_composition(repo):
    with Scene.load(repo / "examples" / "walking_past.json") as scene:
        pose = scene.frames()[0]
        uv, visible = cinecam.project_pose(scene.intrinsics, scene.camera, pose)
        comp = cinecam.evaluate_composition(scene.intrinsics, scene.camera, pose, cinecam.AdjustOptions.default())
    assert uv.shape == (21, 2) and visible.dtype == bool
    np.testing.assert_array_equal(visible, comp.visible)


def test_trajectory_json_round_trips_the_cameras(repo):
    with Scene.load(repo / "examples" / "standing_talk.json") as scene, ExactAdjustor() as adjustor:
        camera, _ = adjustor.adjust(scene.intrinsics, scene.camera, scene.frames()[0])
        traj = json.loads(scene.trajectory_json(np.tile(camera, (scene.frame_count, 1))))
    assert traj["format"] == "cinecam-trajectory" and len(traj["cameras"]) == 150
    np.testing.assert_allclose(traj["cameras"][0], camera, atol=1e-4)
    assert traj["summary"]["frames"] == 150 and traj["metrics"][0]["rotsft_px"] < 1.0


def test_threads_share_one_adjustor_bit_for_bit(repo):
    with Scene.load(repo / "examples" / "standing_talk.json") as scene, ExactAdjustor() as adjustor:
        frames = scene.frames()
        expected = [adjustor.adjust(scene.intrinsics, scene.camera, f)[0] for f in frames]
        failures = []

        def work(k: int) -> None:
            for t in range(k % 3, len(frames), 3):
                got, _ = adjustor.adjust(scene.intrinsics, scene.camera, frames[t])
                if got.tobytes() != expected[t].tobytes():
                    failures.append(("mismatch", t))
                try:  # each thread sees its own error message
                    adjustor.adjust(scene.intrinsics, scene.camera, np.full((21, 6), np.inf))
                except CinecamError as e:
                    if e.status != Status.NON_FINITE:
                        failures.append(("status", e.status))

        threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    assert not failures


def test_handles_close_once_and_refuse_use_after(repo):
    adjustor = ExactAdjustor()
    with adjustor:
        assert not adjustor.closed
    assert adjustor.closed
    adjustor.close()
    with pytest.raises(ValueError, match="closed"):
        adjustor.adjust(Intrinsics(), np.zeros(6), np.zeros(126))


def test_garbage_collection_frees_handles(monkeypatch):
    freed = []
    original = ExactAdjustor._free
    monkeypatch.setattr(ExactAdjustor, "_free", lambda ptr: (freed.append(1), original(ptr)))
    for _ in range(10):
        ExactAdjustor()
    gc.collect()
    assert len(freed) == 10


def test_no_name_is_defined_twice_in_the_package(repo):
    # A second `def`/`class` of a name silently replaces the first (a merge once left two copies
    # of five classes and helpers, and the later, older one won).
    import ast
    import collections

    for path in sorted((repo / "bindings" / "python" / "cinecam").glob("*.py")):
        tree = ast.parse(path.read_text(), str(path))
        scopes = [("module", tree.body)] + [(n.name, n.body) for n in tree.body if isinstance(n, ast.ClassDef)]
        for scope, body in scopes:
            names = [n.name for n in body if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))]
            twice = [name for name, count in collections.Counter(names).items() if count > 1]
            assert not twice, f"{path.name}, {scope}: defined more than once: {twice}"
