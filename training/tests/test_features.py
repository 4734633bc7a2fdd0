"""Wrap invariance: adding 360° to any input angle changes no network input."""
import torch

from cinecam_train import features as ft, golden, projection as pj


def _turns(x: torch.Tensor, angle_slots: list, seed: int) -> torch.Tensor:
    """Adds ±360° (or ±720°) to the angle entries of the last axis."""
    gen = torch.Generator().manual_seed(seed)
    y = x.clone()
    for s in angle_slots:
        y[..., s] += 360.0 * torch.randint(-2, 3, y[..., s].shape, generator=gen)
    return y


def test_psi_features_ignore_whole_turns() -> None:
    case = golden.psi_case()
    intr = pj.Intrinsics(torch.tensor(35.0))
    pose_slots = [j * 6 + k for j in range(21) for k in (3, 4, 5)]
    a = ft.psi_inputs(case["in.pose"].double(), case["in.camera"].double(), intr)
    b = ft.psi_inputs(_turns(case["in.pose"].double(), pose_slots, 1), _turns(case["in.camera"].double(), [3, 4, 5], 2), intr)
    for x, y in ((a.actor, b.actor), (a.camera, b.camera), (a.globals, b.globals), (a.heading, b.heading)):
        torch.testing.assert_close(x, y, atol=1e-9, rtol=0)


def test_g_inputs_ignore_whole_turns_and_outputs_differ_by_whole_turns() -> None:
    case = golden.g_case()
    motion, c0 = case["in.motion"].double(), case["in.c0_star"].double()
    pose_slots = [j * 6 + k for j in range(21) for k in (3, 4, 5)]
    a = ft.g_raw(motion, c0)
    b = ft.g_raw(_turns(motion, pose_slots, 3), _turns(c0, [3, 4, 5], 4))
    for x, y in ((a.m, b.m), (a.v, b.v), (a.cf, b.cf), (a.origin, b.origin), (a.heading, b.heading)):
        torch.testing.assert_close(x, y, atol=1e-8, rtol=0)
    turns = (b.cf_place[..., 3:] - a.cf_place[..., 3:]) / 360.0
    torch.testing.assert_close(turns, turns.round(), atol=1e-9, rtol=0)


def test_canonical_round_trip() -> None:
    gen = torch.Generator().manual_seed(5)
    p = torch.randn(4, 6, generator=gen, dtype=torch.float64) * 30
    origin, h = torch.randn(4, 3, generator=gen, dtype=torch.float64), torch.randn(4, generator=gen, dtype=torch.float64)
    back = ft.to_world_placement(ft.to_canonical_placement(p, origin, h), origin, h)
    torch.testing.assert_close(back, p)


def test_follow_frame_round_trips_and_tracks_a_steady_walk() -> None:
    """Δ relative to the follow frame, back to the world, gives the camera again; on a steady
    walk the spring ends on the hips (it leads by the velocity it trails by), and it starts there."""
    case = golden.g_case()
    motion, c0 = case["in.motion"].double(), case["in.c0_star"].double()
    raw = ft.g_raw(motion, c0)
    frame = ft.OutputFrame("follow", 0.8, 4.0)
    camera = ft.g_to_world(torch.zeros(1, motion.shape[1], 6, dtype=torch.float64), raw)
    delta = ft.g_targets(camera, raw) - ft.follow(raw.m, frame)
    torch.testing.assert_close(ft.g_to_world(delta, raw, frame), camera, atol=1e-9, rtol=0)
    t = torch.arange(300, dtype=torch.float64) / ft.FPS
    m = torch.zeros(1, 300, 189, dtype=torch.float64)
    m[0, :, 0], m[0, :, 2] = 1.4 * t, 0.3 * t  # 1.43 m/s, straight
    f = ft.follow(m, frame)
    assert float(f[0, 0].abs().max()) == 0.0
    assert float((f[0, -1, [0, 2]] - m[0, -1, [0, 2]]).norm()) < 0.03  # v·dt/2 of the held target
    assert float((f[0, 15, [0, 2]] - m[0, 15, [0, 2]]).norm()) > 0.05  # it eases in


def test_spectral_loss_sees_shake_amplitude_but_not_phase() -> None:
    from cinecam_train import losses

    t = torch.arange(150, dtype=torch.float64) / 30.0
    smooth = (0.3 * t)[None, :, None].expand(1, 150, 6)
    shake = torch.sin(2 * torch.pi * 3.5 * t)[None, :, None] * 0.1
    shifted = torch.sin(2 * torch.pi * 3.5 * t + 1.0)[None, :, None] * 0.1
    assert losses.spectral_loss(smooth + shifted, smooth + shake) < 1e-3
    assert losses.spectral_loss(smooth, smooth + shake) > 1.0
    assert losses.spectral_loss(smooth + 2 * shake, smooth + shake) > 0.4
