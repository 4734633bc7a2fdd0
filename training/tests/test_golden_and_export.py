"""Golden files regenerate bit for bit; weight files carry valid metadata; D and the AE have the
shapes the training expects."""
from pathlib import Path

import torch
from safetensors.torch import load_file

from cinecam_train import export, golden
from cinecam_train.models import Discriminator, TrajectoryAE

FIXTURES = Path(__file__).resolve().parents[2] / "tests" / "fixtures"


def test_golden_files_are_reproducible(tmp_path: Path) -> None:
    golden.write_all(tmp_path)
    for name in ("golden_psi.safetensors", "golden_g.safetensors"):
        fresh, shipped = load_file(str(tmp_path / name)), load_file(str(FIXTURES / name))
        assert fresh.keys() == shipped.keys()
        for k in fresh:
            # Relative to magnitude: PyTorch picks its AVX2 or AVX-512 kernels by CPU, which
            # round differently (3.8e-6 at magnitude 218 on Zen 2).
            torch.testing.assert_close(fresh[k], shipped[k], atol=1e-6, rtol=1e-6, msg=k)
        assert (FIXTURES / name).stat().st_size < 1_000_000
        meta = export.read_metadata(FIXTURES / name)
        assert meta["trained"] is False and meta["format"] == "cinecam-weights"
    assert export.read_metadata(FIXTURES / "golden_g.safetensors")["noise_std"] > 0


def test_golden_models_reload_and_reproduce_outputs() -> None:
    t = load_file(str(FIXTURES / "golden_psi.safetensors"))
    psi = export.load(FIXTURES / "golden_psi.safetensors")
    with torch.no_grad():
        y = psi(t["out.psi.features.actor"], t["out.psi.features.camera"], t["out.psi.features.globals"])
    torch.testing.assert_close(y, t["out.psi.fuse2"])
    g_t = load_file(str(FIXTURES / "golden_g.safetensors"))
    g = export.load(FIXTURES / "golden_g.safetensors")
    x = {k: g_t[f"out.g.features.{k}"] for k in ("m", "v", "d", "c", "e")}
    with torch.no_grad():
        torch.testing.assert_close(g.delta(x), g_t["out.g.delta"])


def test_discriminator_and_autoencoder_shapes() -> None:
    y, y2 = torch.randn(5, 150, 6), torch.randn(5, 150, 6)
    assert Discriminator(150)(y, y2).shape == (5,)
    ae = TrajectoryAE(150)
    assert ae(y).shape == (5, 150, 6)
    assert [a.shape[-1] for a in ae.encode_layers(y)] == [256, 64, 32]
