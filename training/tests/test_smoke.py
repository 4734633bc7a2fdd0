"""A smoke training exports weight files that load, with valid metadata."""
from pathlib import Path

from cinecam_train import export, smoke


def test_smoke_training_exports_loadable_models(tmp_path: Path) -> None:
    summary = smoke.run(tmp_path / "smoke", None, None)
    for name in ("psi", "g"):
        path = tmp_path / "smoke" / f"{name}.safetensors"
        meta = export.read_metadata(path)
        assert meta["model"] == name and meta["trained"] is True and meta["version"] == 1
        assert set(meta["provenance"]) >= {"data", "commit", "seed", "steps", "metrics"}
        export.load(path)
    assert summary["psi"]["rotsft_px"] < summary["psi"]["rotsft_before_px"]
