"""The differentiable f_p and composition match the Rust library (through its Python bindings)."""
import os

import numpy as np
import pytest
import torch

from cinecam_train import features as ft, golden, projection as pj

cinecam = pytest.importorskip("cinecam", reason="needs the bindings and CINECAM_LIBRARY") \
    if os.environ.get("CINECAM_LIBRARY") else pytest.skip("CINECAM_LIBRARY is not set", allow_module_level=True)


def _cases():
    gen = torch.Generator().manual_seed(7)
    case = golden.psi_case()
    for i in range(case["in.pose"].shape[0]):
        yield case["in.pose"][i], case["in.camera"][i]
    for _ in range(40):
        place = torch.empty(2).uniform_(-3, 3, generator=gen)
        pose = golden.pose((float(place[0]), 0.0, float(place[1])), float(torch.empty(1).uniform_(-180, 180, generator=gen)), gen,
                           lying=bool(torch.rand(1, generator=gen) < 0.3))
        centre = pose.reshape(21, 6)[1, :3]
        cam = golden.look_at(centre + torch.randn(3, generator=gen) * 3 + torch.tensor([0, 1.0, 0]), centre + torch.randn(3, generator=gen) * 0.4,
                             float(torch.randn(1, generator=gen) * 10))
        yield pose, cam


@pytest.mark.parametrize("gate_fit,focal", [(1, 35.0), (0, 24.0), (2, 85.0), (3, 50.0)])
def test_projection_and_composition_match_rust(gate_fit: int, focal: float) -> None:
    intr_rs = cinecam.Intrinsics(focal_length_mm=focal, gate_fit=cinecam.GateFit(gate_fit))
    intr = pj.Intrinsics(torch.tensor(focal, dtype=torch.float64), gate_fit=gate_fit)
    for pose, cam in _cases():
        uv_rs, vis_rs = cinecam.project_pose(intr_rs, cam.numpy(), pose.numpy())
        pos = ft.positions(pose.double())[None]
        uv, _, vis = pj.project(pos, cam.double()[None], intr)
        np.testing.assert_allclose(uv[0].numpy(), uv_rs, atol=5e-3, rtol=1e-4)  # Rust works in f32
        assert (vis[0].numpy() == vis_rs).all()
        comp_rs = cinecam.evaluate_composition(intr_rs, cam.numpy(), pose.numpy())
        comp = pj.evaluate(pos, cam.double()[None], intr)
        assert bool(comp.is_standing[0]) == comp_rs.standing
        assert abs((float(comp.ra_deg[0]) - comp_rs.relative_angle_deg + 180) % 360 - 180) < 1e-2
        if comp_rs.rotsft_px is None:
            assert not bool(comp.has_centre[0])
        else:
            np.testing.assert_allclose(comp.centre[0].numpy(), comp_rs.body_centre_px, atol=5e-3)
            assert abs(float(comp.rotsft_px()[0]) - comp_rs.rotsft_px) < 5e-3
