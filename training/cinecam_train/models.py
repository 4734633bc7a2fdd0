"""ψ (aesthetic adjustor), G (trajectory generator) and, for training only, the Siamese
discriminator D and the trajectory autoencoder that stands in for VGG.

ψ and G follow docs/MODELS.md to the letter: module names are the safetensors tensor names, and
`forward(..., trace)` records every intermediate output under the names the golden files use
(`out.psi.actor`, `out.g.enc.latent`, ...), so the Rust runtime can be checked layer by layer.
"""
from __future__ import annotations

import math
from typing import Dict, Optional

import torch
from torch import Tensor, nn

from .features import PART_ORDER, PARTS, OutputFrame

SLOPE = 0.2
Trace = Optional[Dict[str, Tensor]]


def _record(trace: Trace, name: str, value: Tensor) -> None:
    if trace is not None:
        trace[name] = value.detach().clone()


class Block(nn.Module):
    """`Linear → LayerNorm(eps 1e-5) → LeakyReLU(0.2)`; tensors `<name>.linear.*`, `<name>.norm.*`."""

    def __init__(self, n_in: int, n_out: int) -> None:
        super().__init__()
        self.linear = nn.Linear(n_in, n_out)
        self.norm = nn.LayerNorm(n_out, eps=1e-5)

    def forward(self, x: Tensor) -> Tensor:
        return nn.functional.leaky_relu(self.norm(self.linear(x)), SLOPE)


class Attention(nn.Module):
    """ψ's branch: `Zγ = γ(X)`, self-attention `Zω` over the tokens, `LReLU(LN(Zγ + α·Zω))`,
    then the mean over tokens (the branch's output)."""

    def __init__(self, k: int, d: int) -> None:
        super().__init__()
        self.gamma = nn.Linear(k, d)
        self.q = nn.Linear(d, d, bias=False)
        self.k = nn.Linear(d, d, bias=False)
        self.v = nn.Linear(d, d, bias=False)
        self.alpha = nn.Parameter(torch.full((1,), 0.5))
        self.norm = nn.LayerNorm(d, eps=1e-5)
        self.scale = 1.0 / math.sqrt(d)

    def forward(self, x: Tensor, name: str, trace: Trace = None) -> Tensor:
        zg = self.gamma(x)
        att = torch.softmax(self.q(zg) @ self.k(zg).transpose(-1, -2) * self.scale, -1)
        zw = att @ self.v(zg)
        z = nn.functional.leaky_relu(self.norm(zg + self.alpha * zw), SLOPE)
        _record(trace, f"out.{name}.gamma", zg)
        _record(trace, f"out.{name}.attention", zw)
        _record(trace, f"out.{name}.tokens", z)
        out = z.mean(-2)
        _record(trace, f"out.{name}", out)
        return out


class Psi(nn.Module):
    """The aesthetic adjustor: actor and camera attention branches, fused by two layers into y (6)."""

    def __init__(self, a: int = 32, b: int = 16, f: int = 64) -> None:
        super().__init__()
        self.sizes = {"A": a, "B": b, "F": f}
        self.actor = Attention(8, a)
        self.camera = Attention(8, b)
        self.fuse1 = Block(a + b + 10, f)
        self.fuse2 = nn.Linear(f, 6)

    def forward(self, actor: Tensor, camera: Tensor, globals_: Tensor, trace: Trace = None) -> Tensor:
        za = self.actor(actor, "psi.actor", trace)
        zc = self.camera(camera, "psi.camera", trace)
        h = self.fuse1(torch.cat([za, zc, globals_], -1))
        _record(trace, "out.psi.fuse1", h)
        y = self.fuse2(h)
        _record(trace, "out.psi.fuse2", y)
        return y


class GNorm(nn.Module):
    """G's normalisation statistics, stored as buffers so they travel in the weight file."""

    def __init__(self) -> None:
        super().__init__()
        for name, n in (("m_mean", 189), ("m_std", 189), ("v_std", 189), ("c_mean", 9), ("c_std", 9), ("out_std", 6)):
            self.register_buffer(name, torch.zeros(n) if name.endswith("mean") else torch.ones(n))


class Encoder(nn.Module):
    """Per-part blocks over d = |v|, the latent block Zl and the softmax saliency Zs."""

    def __init__(self, p: int, l: int) -> None:
        super().__init__()
        self.head = Block(18, p)
        self.arms = Block(72, p)
        self.torso = Block(27, p)
        self.legs = Block(72, p)
        self.latent = Block(4 * p, l)
        self.saliency = nn.Linear(4 * p, l)

    def forward(self, d: Tensor, trace: Trace = None) -> tuple[Tensor, Tensor]:
        parts = []
        for name in PART_ORDER:
            lo, hi = PARTS[name]
            z = getattr(self, name)(d[..., lo * 9:hi * 9])
            _record(trace, f"out.g.enc.{name}", z)
            parts.append(z)
        zk = torch.cat(parts, -1)
        zl = self.latent(zk)
        zs = torch.softmax(self.saliency(zk), -1)
        _record(trace, "out.g.enc.latent", zl)
        _record(trace, "out.g.enc.saliency", zs)
        return zl, zs


class Decoder(nn.Module):
    """Input block over (v, m, c), modulation by the encoder, a GRU with ln E appended, the head."""

    def __init__(self, l: int, h: int, k: int) -> None:
        super().__init__()
        self.input = Block(189 + 189 + 9, l)
        self.gru = nn.GRU(l + 1, h, num_layers=1, batch_first=True)
        self.head1 = nn.Linear(h, k)
        self.head2 = nn.Linear(k, 6)

    def forward(self, x: Dict[str, Tensor], zl: Tensor, zs: Tensor, trace: Trace = None) -> Tensor:
        d = self.input(torch.cat([x["v"], x["m"], x["c"]], -1))
        mixed = d * zs + zl
        _record(trace, "out.g.dec.input", d)
        _record(trace, "out.g.dec.mixed", mixed)
        hs, _ = self.gru(torch.cat([mixed, x["e"]], -1))
        _record(trace, "out.g.dec.gru", hs)
        k = nn.functional.leaky_relu(self.head1(hs), SLOPE)
        _record(trace, "out.g.dec.head1", k)
        y = self.head2(k)
        _record(trace, "out.g.dec.head2", y)
        return y


class G(nn.Module):
    """The trajectory generator: `y = G(m, v, d, c, e)`, then Δ = y ⊙ out_std (features.g_to_world)."""

    def __init__(self, p: int = 32, l: int = 64, h: int = 64, k: int = 32,
                 output_frame: OutputFrame = OutputFrame()) -> None:
        super().__init__()
        self.sizes = {"P": p, "L": l, "H": h, "K": k}
        # What Δ is relative to (docs/MODELS.md, "Output"): the start camera (rounds 1–2) or the
        # start camera carried along by the follow spring (round 3 on). Travels as metadata.
        self.output_frame = output_frame
        self.norm = GNorm()
        self.enc = Encoder(p, l)
        self.dec = Decoder(l, h, k)

    def norm_dict(self) -> Dict[str, Tensor]:
        return {f"g.norm.{n}": b for n, b in self.norm.named_buffers()}

    def forward(self, x: Dict[str, Tensor], trace: Trace = None) -> Tensor:
        zl, zs = self.enc(x["d"], trace)
        return self.dec(x, zl, zs, trace)

    def delta(self, x: Dict[str, Tensor], trace: Trace = None) -> Tensor:
        """Δ (B, T, 6) in degrees and metres: the network output scaled by `out_std`."""
        out = self(x, trace) * self.norm.out_std
        _record(trace, "out.g.delta", out)
        return out


class Discriminator(nn.Module):
    """Siamese D (training only): one branch of three Blocks over a flattened normalised
    trajectory (T × 6 values and their T − 1 frame differences, ×10 so shake is visible),
    applied with shared weights to both members of a pair, features concatenated, then a
    classifier giving the logit of "these two trajectories match"."""

    def __init__(self, frames: int, width: int = 128) -> None:
        super().__init__()
        n_in = frames * 6 + (frames - 1) * 6
        self.branch = nn.Sequential(Block(n_in, width), Block(width, width // 2), Block(width // 2, width // 4))
        self.classifier = nn.Sequential(nn.Linear(width // 2, width // 4), nn.LeakyReLU(SLOPE), nn.Linear(width // 4, 1))

    def features(self, y: Tensor) -> Tensor:
        diff = (y[:, 1:] - y[:, :-1]) * 10.0
        return self.branch(torch.cat([y.flatten(1), diff.flatten(1)], -1))

    def forward(self, a: Tensor, b: Tensor) -> Tensor:
        return self.classifier(torch.cat([self.features(a), self.features(b)], -1)).squeeze(-1)


class TrajectoryAE(nn.Module):
    """Small autoencoder of normalised trajectories (T × 6): its frozen encoder replaces VGG as
    the feature network of L_feat and of the LPIPS-like and FID-like metrics.

    An MLP of Blocks (no convolutions) so a Rust evaluator can reuse the same kernels."""

    def __init__(self, frames: int, hidden: int = 256, latent: int = 32) -> None:
        super().__init__()
        n = frames * 6
        self.enc1 = Block(n, hidden)
        self.enc2 = Block(hidden, 64)
        self.enc3 = nn.Linear(64, latent)
        self.dec1 = Block(latent, hidden)
        self.dec2 = nn.Linear(hidden, n)
        self.frames = frames

    def encode_layers(self, y: Tensor) -> list[Tensor]:
        """Activations of the three encoder layers (the LPIPS-like metric compares all of them)."""
        h1 = self.enc1(y.flatten(1))
        h2 = self.enc2(h1)
        return [h1, h2, self.enc3(h2)]

    def encode(self, y: Tensor) -> Tensor:
        return self.encode_layers(y)[-1]

    def forward(self, y: Tensor) -> Tensor:
        return self.dec2(self.dec1(self.encode(y))).reshape(y.shape[0], self.frames, 6)
