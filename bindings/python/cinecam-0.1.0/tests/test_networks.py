"""The networks (ψ Adjustor, G Generator, Stream) against the real cdylib, on untrained weight files
from $CINECAM_TEST_WEIGHTS (scripts/test-bindings.sh writes them with
`cargo run --example write_test_weights -- DIR`)."""
from __future__ import annotations

import os
import threading
from pathlib import Path

import numpy as np
import pytest

import cinecam
from cinecam import Adjustor, CinecamError, ExactAdjustor, Generator, Intrinsics, Scene, Status, Stream


@pytest.fixture(scope="module")
def weights() -> Path:
    d = os.environ.get("CINECAM_TEST_WEIGHTS")
    if not d:
        pytest.fail("set CINECAM_TEST_WEIGHTS to a folder made by `cargo run --example write_test_weights -- DIR`")
    return Path(d)


@pytest.fixture(scope="module")
def scene(repo):
    with Scene.load(repo / "examples" / "standing_talk.json") as s:
        yield s


@pytest.fixture()
def g(weights):
    with Generator(weights / "g.safetensors") as gen:
        yield gen


@pytest.fixture()
def psi(weights):
    with Adjustor(weights / "psi.safetensors") as a:
        yield a


@pytest.mark.parametrize("cls, model", [(Generator, "g"), (Adjustor, "psi")])
def test_default_is_not_available_or_loads(cls, model):
    try:
        with cls.default() as net:
            assert net.metadata["model"] == model
    except CinecamError as e:
        assert e.status == Status.NOT_AVAILABLE and "no trained" in e.native_message


def test_weights_load_from_path_or_bytes_with_metadata(weights, scene, g, psi):
    assert g.metadata["model"] == "g" and g.metadata["trained"] is False
    assert psi.metadata["model"] == "psi"
    with Generator.from_bytes((weights / "g.safetensors").read_bytes()) as g2, Generator(str(weights / "g.safetensors")) as g3:
        frames = scene.frames()
        a = g.generate(frames, 1.5, scene.camera, seed=42, intrinsics=scene.intrinsics)
        assert np.array_equal(a, g2.generate(frames, 1.5, scene.camera, seed=42, intrinsics=scene.intrinsics))
        assert np.array_equal(a, g3.generate(frames, 1.5, scene.camera, seed=42, intrinsics=scene.intrinsics))


def test_bf16_generator_is_a_new_handle_close_to_f32(scene, g):
    frames = scene.frames()
    with g.with_precision(cinecam.Precision.BF16) as half:
        a = g.generate(frames, 1.5, scene.camera, seed=3, intrinsics=scene.intrinsics)
        b = half.generate(frames, 1.5, scene.camera, seed=3, intrinsics=scene.intrinsics)
        np.testing.assert_allclose(b, a, atol=5e-3)
        with pytest.raises(CinecamError, match="bf16 already"):
            half.with_precision(cinecam.Precision.F32)
    with pytest.raises(ValueError):
        g.with_precision(7)


def test_generate_is_deterministic_per_seed(scene, g, psi):
    frames = scene.frames()
    i = scene.intrinsics
    a = g.generate(frames, 1.5, scene.camera, seed=42, intrinsics=i)
    assert a.shape == (scene.frame_count, 6) and a.dtype == np.float32 and np.isfinite(a).all()
    assert a.tobytes() == g.generate(frames.reshape(-1, 126), 1.5, scene.camera.tolist(), 42, intrinsics=i).tobytes()
    assert not np.array_equal(a, g.generate(frames, 1.5, scene.camera, seed=43, intrinsics=i))
    np.testing.assert_allclose(g.generate(frames, np.full(scene.frame_count, 1.5), scene.camera, 42, intrinsics=i), a, atol=1e-5)
    rising = np.linspace(0.5, 2.5, scene.frame_count)
    assert g.generate(frames, rising, scene.camera, 42, intrinsics=i).shape == a.shape
    # adjust=True (the default) = adjust first, then generate with adjust=False
    with ExactAdjustor() as exact:
        start, _ = exact.adjust(i, scene.camera, frames[0])
    assert np.array_equal(a, g.generate(frames, 1.5, start, 42, adjust=False, intrinsics=i))
    assert not np.array_equal(a, g.generate(frames, 1.5, scene.camera, 42, adjust=False, intrinsics=i))
    psi_start, report = psi.adjust(i, scene.camera, frames[0])
    assert report.method == cinecam.AdjustMethod.NETWORK
    assert np.array_equal(g.generate(frames, 1.5, scene.camera, 42, adjustor=psi, intrinsics=i),
                          g.generate(frames, 1.5, psi_start, 42, adjust=False, intrinsics=i))


@pytest.mark.parametrize("threads", [0, 1, 3])
def test_batch_equals_shot_by_shot_with_seed_plus_k(repo, g, threads):
    shots = [Scene.load(repo / "examples" / f"{n}.json") for n in ("standing_talk", "walking_past", "sitting")]
    frames = min(s.frame_count for s in shots)
    motion = np.stack([s.frames()[:frames] for s in shots])
    emotions = np.array([0.5, 1.5, 2.5])
    cameras = np.stack([s.camera for s in shots])
    i = shots[0].intrinsics
    batch = g.generate_batch(motion, emotions, cameras, seed=7, intrinsics=i, threads=threads)
    assert batch.shape == (3, frames, 6)
    for k in range(3):
        assert np.array_equal(batch[k], g.generate(motion[k], emotions[k], cameras[k], seed=7 + k, intrinsics=i))
    for s in shots:
        s.close()


def test_stream_equals_generate_and_outlives_its_generator(repo, weights):
    with Scene.load(repo / "examples" / "walking_past.json") as scene, ExactAdjustor() as exact:
        frames = scene.frames()
        start, _ = exact.adjust(scene.intrinsics, scene.camera, frames[0])
        g = Generator(weights / "g.safetensors")
        expected = g.generate(frames, 1.2, start, seed=9, adjust=False, intrinsics=scene.intrinsics)
        with g.stream(start, 1.2, seed=9) as stream:
            g.close()  # the stream shares the weights
            got = np.stack([stream.push(f) for f in frames])
            np.testing.assert_allclose(got, expected, atol=1e-4, rtol=0)
            stream.reset()
            np.testing.assert_allclose(stream.push(frames[0].reshape(-1)), got[0], atol=1e-6, rtol=0)
            with pytest.raises(CinecamError) as e:
                stream.push(np.full((21, 6), np.nan))
            assert e.value.status == Status.NON_FINITE
            with pytest.raises(ValueError, match="pose"):
                stream.push(np.zeros(125))
        assert stream.closed
        with pytest.raises(ValueError, match="closed"):
            Stream(g, start, 1.0)


def test_errors_carry_the_native_status_and_message(weights, scene, g):
    frames = scene.frames()
    with pytest.raises(CinecamError) as e:
        g.generate(frames, 0.0, scene.camera)
    assert e.value.status == Status.INVALID_ARGUMENT and "emotion[0]" in e.value.native_message
    assert g.generate(frames, 1.0, scene.camera, seed=2**64 - 1).shape == (150, 6)  # the whole u64 seed range
    with pytest.raises(CinecamError) as e:
        g.stream(scene.camera, -1.0)
    assert e.value.status == Status.INVALID_ARGUMENT
    with pytest.raises(CinecamError) as e:
        Generator(weights / "psi.safetensors")
    assert e.value.status == Status.PARSE_ERROR and 'expected "g"' in e.value.native_message
    with pytest.raises(CinecamError) as e:
        Adjustor(weights / "g.safetensors")
    assert e.value.status == Status.PARSE_ERROR
    with pytest.raises(CinecamError) as e:
        Generator("/no/such/file")
    assert e.value.status == Status.INVALID_ARGUMENT and "/no/such/file" in e.value.native_message
    with pytest.raises(CinecamError) as e:
        Generator.from_bytes(b"xx")
    assert e.value.status == Status.PARSE_ERROR


@pytest.mark.parametrize("call, what", [
    (lambda g, f, c: g.generate(f[:, :20], 1.0, c), "motion"),
    (lambda g, f, c: g.generate(f, np.ones(3), c), r"emotion: expected a float or shape \(150,\)"),
    (lambda g, f, c: g.generate(f, 1.0, c[:5]), "camera"),
    (lambda g, f, c: g.generate_batch(f[None], [1.0, 2.0], c[None]), "emotions"),
    (lambda g, f, c: g.generate_batch(f[None], [1.0], np.stack([c, c])), "cameras"),
    (lambda g, f, c: g.generate_batch(f, [1.0], c[None]), "motion"),
    (lambda g, f, c: g.generate(f, 1.0, c, adjustor="psi"), "adjustor"),
])
def test_shapes_are_checked_before_the_call(scene, g, call, what):
    with pytest.raises((ValueError, TypeError), match=what):
        call(g, scene.frames(), scene.camera)


def test_adjust_batch_equals_one_by_one(repo, psi):
    with Scene.load(repo / "examples" / "sitting.json") as scene:
        poses = scene.frames()[:4]
        cameras = np.tile(scene.camera, (4, 1))
        batch = psi.adjust_batch(scene.intrinsics, cameras, poses)
        for k in range(4):
            assert np.array_equal(batch[k], psi.adjust(scene.intrinsics, scene.camera, poses[k])[0])
        with pytest.raises(ValueError, match="poses"):
            psi.adjust_batch(scene.intrinsics, cameras, poses[:3])


def test_threads_share_one_generator_bit_for_bit(scene, g, psi):
    frames = scene.frames()
    i = scene.intrinsics

    def shot(s: int) -> np.ndarray:
        return g.generate(frames, 0.5 + 0.8 * s, scene.camera, seed=s, adjustor=psi if s % 2 == 0 else None, intrinsics=i)

    expected = [shot(s) for s in range(4)]
    failures = []

    def work(k: int) -> None:
        for _ in range(3):
            for s in range(4):
                t = (s + k) % 4
                if shot(t).tobytes() != expected[t].tobytes():
                    failures.append(("mismatch", k, t))
                try:  # each thread sees its own error message
                    g.generate(frames, 3.1 + 0.1 * k, scene.camera, intrinsics=i)  # above the model's range
                    failures.append(("no error", k))
                except CinecamError as e:
                    if f"emotion[0] is {3.1 + 0.1 * k:.1f}" not in e.native_message:
                        failures.append(("message", k, e.native_message))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures


def test_closed_networks_refuse_use(weights):
    g = Generator(weights / "g.safetensors")
    with Adjustor(weights / "psi.safetensors") as psi:
        pass
    g.close()
    g.close()
    with pytest.raises(ValueError, match="closed"):
        g.generate(np.zeros((1, 126)), 1.0, np.zeros(6))
    with pytest.raises(ValueError, match="closed"):
        psi.adjust(Intrinsics(), np.zeros(6), np.zeros(126))
    with pytest.raises(ValueError, match="closed"):
        Generator(weights / "g.safetensors").generate(np.zeros((1, 126)), 1.0, np.zeros(6), adjustor=psi)
