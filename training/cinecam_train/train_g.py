"""Training of G (paper §C and "Training details"): L_mse + TV pretraining, the trajectory
autoencoder that replaces VGG, then adversarial training with the Siamese D plus L_feat and L_shp
(λ_mse = 10, λ_feat = 0.5, λ_shp = 1, λ_adv = 0.2; both learning rates 1e-4).

Everything is compared in normalised canonical units y = Δ / out_std (what G outputs before the
skip connection), so the six axes carry equal weight.
"""
from __future__ import annotations

import copy
import dataclasses
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Dict, Optional, Tuple

import numpy as np
import torch
from torch import Tensor
from tqdm import tqdm

from . import data, export, features as ft, losses
from .models import G, Discriminator, TrajectoryAE
from .runs import Run, seed_everything

# Which trajectory terms each adversarial variant keeps (L_mse and L_adv always).
ADV_VARIANTS: Dict[str, Dict[str, bool]] = {
    "g_no_feat_shp": {"feat": False, "shp": False},
    "g_no_shp": {"feat": True, "shp": False},
    "g": {"feat": True, "shp": True},
}


@dataclass
class GConfig:
    pretrain_steps: int = 1500
    adv_steps: int = 600
    ae_steps: int = 800
    batch: int = 16
    pretrain_lr: float = 0.002
    # ÷10 at these fractions of the pretraining (the paper: every 25 of 100 epochs, i.e. 0.25,
    # 0.5, 0.75; at a CPU budget the early decays starve the run, so `cpu` decays later).
    pretrain_milestones: Tuple[float, ...] = (0.25, 0.5, 0.75)
    adv_lr: float = 1e-4
    noise_std: float = 0.05
    train_limit: int = 4096  # 0: every training window
    test_limit: int = 1024
    # PlainCam (E = 1 windows only): its own, shorter schedule (0: the same as G's).
    plain_pretrain_steps: int = 0
    plain_adv_steps: int = 0
    # What G's Δ is relative to (features.OutputFrame): "start" (rounds 1–2) or "follow" with
    # the follow spring's settling time and velocity smoothing.
    output_frame: str = "follow"
    follow_damping_s: float = 1.0
    follow_velocity_omega: float = 3.0
    # Weight of losses.spectral_loss (shake amplitude and smoothness matched per window) in both
    # phases; 0 leaves the paper's losses alone. It compares camera paths (Δ + F, relative to
    # C0*), not Δ: in the follow frame Δ carries the follow's own motion, and matching its jerk would
    # add that jerk to the camera instead of cancelling it.
    spec_weight: float = 0.0
    # Windows drawn with probability ∝ 1 + travel_weight · (hips travel over the window, m): the G
    # set is mostly actions on the spot (median travel 1.2 cm), so locomotion is rare without it.
    travel_weight: float = 0.0
    # σ (metres) of per-frame noise on the joint positions G reads (not on F or the target): a
    # live host resamples poses between its frames, and G must not amplify mm-level differences.
    pose_noise_m: float = 0.0
    seed: int = 0


def frame(cfg: GConfig) -> ft.OutputFrame:
    return ft.OutputFrame(cfg.output_frame, cfg.follow_damping_s, cfg.follow_velocity_omega)


def start_still(model: G) -> None:
    """Zero output layer: training starts from the still camera C' = C^f (the skip connection)."""
    torch.nn.init.zeros_(model.dec.head2.weight)
    torch.nn.init.zeros_(model.dec.head2.bias)


def fit_norm(model: G, train: Dict[str, Tensor]) -> None:
    """Normalisation statistics over the training windows (stds clamped below at 1e-3)."""
    m = train["m"]
    m_mean, m_std = ft.stats(m, (0, 1))
    v = (m[:, 1:] - m[:, :-1]) * ft.FPS
    _, v_std = ft.stats(torch.cat([torch.zeros_like(v[:, :1]), v], 1), (0, 1))
    c_mean, c_std = ft.stats(train["cf"], (0,))
    _, out_std = ft.stats(train["delta"], (0, 1))
    for name, value in (("m_mean", m_mean), ("m_std", m_std), ("v_std", v_std), ("c_mean", c_mean),
                        ("c_std", c_std), ("out_std", out_std)):
        getattr(model.norm, name).copy_(value)


def batch_inputs(model: G, d: Dict[str, Tensor], idx: Tensor, noise_std: float,
                 gen: Optional[torch.Generator], pose_noise_m: float = 0.0) -> Tuple[Dict[str, Tensor], Tensor, Tensor]:
    """Normalised inputs (with noise on c, and on the joint positions if `pose_noise_m`, when `gen`
    is given), the normalised target y and the output frame's displacement f in the same units
    (y + f is the camera path from C0*)."""
    raw = data.g_batch_raw(d, idx)
    f = d["follow"][idx] / model.norm.out_std
    b, t = raw.m.shape[:2]
    if gen is not None and pose_noise_m:
        m = raw.m.clone()
        m.view(b, t, 21, 9)[..., :3] += torch.randn(b, t, 21, 3, generator=gen) * pose_noise_m
        v = torch.zeros_like(m)
        v[:, 1:] = (m[:, 1:] - m[:, :-1]) * ft.FPS  # V from the noisy M, as a host's would be
        raw = dataclasses.replace(raw, m=m, v=v)
    noise = torch.randn(b, t, 9, generator=gen) * noise_std if gen is not None else torch.zeros(b, t, 9)
    x = ft.g_normalise(raw, d["emotion"][idx], model.norm_dict(), noise)
    return x, d["delta"][idx] / model.norm.out_std, f


class Batches:
    """Seeded shuffled minibatches over the windows, epoch after epoch; with `weights`, each
    batch is drawn with replacement in proportion to them instead."""

    def __init__(self, n: int, batch: int, seed: int, weights: Optional[Tensor] = None) -> None:
        self.n, self.batch, self.weights = n, batch, weights
        self.gen = torch.Generator().manual_seed(seed)
        self.perm, self.at = torch.randperm(n, generator=self.gen), 0

    def next(self) -> Tensor:
        if self.weights is not None:
            return torch.multinomial(self.weights, self.batch, replacement=True, generator=self.gen)
        if self.at + self.batch > self.n:
            self.perm, self.at = torch.randperm(self.n, generator=self.gen), 0
        self.at += self.batch
        return self.perm[self.at - self.batch:self.at]


@torch.no_grad()
def predict(model: G, d: Dict[str, Tensor]) -> Tuple[Tensor, Tensor]:
    """Noise-free predictions and targets (normalised) for every window of `d`."""
    model.eval()
    outs, targets = [], []
    for idx in torch.arange(d["m"].shape[0]).split(128):
        x, y, _ = batch_inputs(model, d, idx, 0.0, None)
        outs.append(model(x))
        targets.append(y)
    model.train()
    return torch.cat(outs), torch.cat(targets)


def travel_weights(cfg: GConfig, d: Dict[str, Tensor]) -> Optional[Tensor]:
    """1 + travel_weight · the hips' horizontal travel from the first to the last frame (m)."""
    if not cfg.travel_weight:
        return None
    hips = d["m"][:, :, [0, 2]]
    return 1.0 + cfg.travel_weight * (hips[:, -1] - hips[:, 0]).norm(dim=-1).double()


def pretrain(cfg: GConfig, model: G, train: Dict[str, Tensor], run: Run, name: str, steps: Optional[int] = None) -> None:
    """L_mse + TV, Adam `pretrain_lr` ÷10 at `pretrain_milestones` (fractions of the run)."""
    steps = steps if steps is not None else cfg.pretrain_steps
    opt = torch.optim.Adam(model.parameters(), lr=cfg.pretrain_lr)
    sched = torch.optim.lr_scheduler.MultiStepLR(opt, [max(1, round(f * steps)) for f in cfg.pretrain_milestones], 0.1)
    batches = Batches(train["m"].shape[0], cfg.batch, cfg.seed, travel_weights(cfg, train))
    gen = torch.Generator().manual_seed(cfg.seed + 1)
    bar = tqdm(range(steps), desc=f"pretrain {name}", unit="step")
    for step in bar:
        x, y, f = batch_inputs(model, train, batches.next(), cfg.noise_std, gen, cfg.pose_noise_m)
        y_hat = model(x)
        loss = losses.point_loss(y_hat, y)
        if cfg.spec_weight:
            loss = loss + cfg.spec_weight * losses.spectral_loss(y_hat + f, y + f)
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        sched.step()
        if step % 50 == 0 or step == steps - 1:
            bar.set_postfix(loss=f"{loss.item():.4f}")
            run.info(f"pretrain {name} step {step} loss {loss.item():.5f} mse {losses.mse(y_hat, y).item():.5f}")


def train_ae(cfg: GConfig, train: Dict[str, Tensor], out_std: Tensor, run: Run) -> TrajectoryAE:
    """The trajectory autoencoder on ground-truth trajectories; returned frozen."""
    frames = train["delta"].shape[1]
    torch.manual_seed(cfg.seed + 5)  # its own seed: G's process and PlainCam's train the same AE
    ae = TrajectoryAE(frames)
    opt = torch.optim.Adam(ae.parameters(), lr=1e-3)
    y_all = train["delta"] / out_std
    batches = Batches(y_all.shape[0], 64, cfg.seed + 2)
    bar = tqdm(range(cfg.ae_steps), desc="trajectory AE", unit="step")
    for step in bar:
        y = y_all[batches.next()]
        loss = losses.mse(ae(y), y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 100 == 0 or step == cfg.ae_steps - 1:
            bar.set_postfix(loss=f"{loss.item():.4f}")
            run.info(f"ae step {step} reconstruction mse {loss.item():.5f}")
    ae.eval()
    for p in ae.parameters():
        p.requires_grad_(False)
    return ae


def adversarial(cfg: GConfig, model: G, ae: TrajectoryAE, train: Dict[str, Tensor], uses: Dict[str, bool],
                run: Run, name: str, steps: Optional[int] = None) -> None:
    """G against the Siamese D with L_g = 10·L_mse + 0.5·L_feat + 1·L_shp + 0.2·L_adv (terms per variant)."""
    disc = Discriminator(train["delta"].shape[1])
    opt_g = torch.optim.Adam(model.parameters(), lr=cfg.adv_lr)
    opt_d = torch.optim.Adam(disc.parameters(), lr=cfg.adv_lr)
    batches = Batches(train["m"].shape[0], cfg.batch, cfg.seed + 3, travel_weights(cfg, train))
    gen = torch.Generator().manual_seed(cfg.seed + 4)
    lam = losses.G_LAMBDA
    steps = steps if steps is not None else cfg.adv_steps
    bar = tqdm(range(steps), desc=f"adversarial {name}", unit="step")
    for step in bar:
        x, y, f = batch_inputs(model, train, batches.next(), cfg.noise_std, gen, cfg.pose_noise_m)
        y_hat = model(x)
        loss_d = losses.adversarial_d(disc, y_hat, y)
        opt_d.zero_grad()
        loss_d.backward()
        opt_d.step()
        terms = {"mse": losses.point_loss(y_hat, y), "adv": losses.adversarial_g(disc, y_hat, y)}
        if uses["feat"]:
            terms["feat"] = losses.feature_loss(ae, y_hat, y)
        if uses["shp"]:
            terms["shp"] = losses.shape_loss(y_hat, y)
        if cfg.spec_weight:
            terms["spec"] = losses.spectral_loss(y_hat + f, y + f)
        loss = sum(lam.get(k, cfg.spec_weight) * v for k, v in terms.items())
        opt_g.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt_g.step()
        if step % 50 == 0 or step == steps - 1:
            bar.set_postfix(g=f"{loss.item():.4f}", d=f"{loss_d.item():.3f}")
            run.info(f"adv {name} step {step} d {loss_d.item():.4f} " + " ".join(f"{k} {v.item():.5f}" for k, v in terms.items()))


def plain(d: Dict[str, Tensor]) -> Dict[str, Tensor]:
    """PlainCam's data: only windows the director shot with E = 1, so the emotion variance is gone."""
    keep = d["emotion"] == 1.0
    return {k: v[keep] for k, v in d.items()}


def save(model: G, path: Path, cfg: GConfig, dataset: Path, name: str, steps: int, metrics: Dict) -> None:
    provenance = {"data": f"g set sha256:{data.manifest_hash(dataset)}", "commit": export.git_commit(),
                  "seed": cfg.seed, "steps": steps, "variant": name, "metrics": metrics}
    export.save(model, path, trained=True, noise_std=cfg.noise_std, provenance=provenance)


AMP_LEVELS = (0.5, 0.75, 1.0, 1.5, 2.0)


def amplitude_by_emotion(y_hat: Tensor, y: Tensor, emotion: Tensor) -> Dict[str, object]:
    """Whether G has learnt the emotion-dependent amplitude (Table III's question, on the test
    windows): the exact f_amp summed over the six axes (normalised units) of the generated and the
    director's trajectories, averaged per E bin (each window's E to the nearest of Table III's
    levels in log space); `amp_pcc_e` is the Pearson correlation of the generated bin means with
    E, `amp_ratio` the generated mean over the director's (1 = as much shake as the director) and
    `amp_pcc_windows` the per-window correlation of generated and director amplitudes."""
    amp_hat = losses.hard_amplitude(y_hat.numpy()).sum(-1)
    amp = losses.hard_amplitude(y.numpy()).sum(-1)
    levels = np.array(AMP_LEVELS)
    bins = np.abs(np.log(emotion.numpy())[:, None] - np.log(levels)[None]).argmin(1)
    used = [i for i in range(len(levels)) if (bins == i).any()]
    gen = [float(amp_hat[bins == i].mean()) for i in used]
    ref = [float(amp[bins == i].mean()) for i in used]

    def pcc(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.corrcoef(a, b)[0, 1]) if len(a) > 1 and np.std(a) > 0 and np.std(b) > 0 else float("nan")

    return {"amp_e": [float(levels[i]) for i in used], "amp_windows": [int((bins == i).sum()) for i in used],
            "amp_gen": gen, "amp_ref": ref, "amp_pcc_e": pcc(levels[used], np.array(gen)),
            "amp_ratio": float(amp_hat.mean() / max(amp.mean(), 1e-12)), "amp_pcc_windows": pcc(amp_hat, amp)}


def _limit(n: int) -> Optional[int]:
    return n or None


def train_all(cfg: GConfig, dataset: Path, out: Path, cache: Optional[Path], variants: Tuple[str, ...]) -> Dict[str, Dict]:
    """Pretrain once, train the AE, branch the adversarial variants (and PlainCam) from it.

    Writes `<out>/<variant>.safetensors` and `<out>/metrics.json`; EmoCam is G w/o L_shp by the
    paper's definition, so `emocam` is that same model saved under its own name. PlainCam shares
    nothing with the other variants but the normalisation's `out_std` and the (deterministic) AE,
    so `variants=("plaincam",)` trains it alone, without G's pretraining (`all` runs it in a
    second process once ψ is done)."""
    run = Run(out, dict(asdict(cfg), dataset=str(dataset), variants=list(variants)))
    seed_everything(cfg.seed)
    train = data.load_g(dataset, "train", _limit(cfg.train_limit), cache)
    test = data.load_g(dataset, "test", _limit(cfg.test_limit), cache)
    run.info(f"train windows {train['m'].shape[0]}, test windows {test['m'].shape[0]}")
    for d in (train, test):  # the output frame once per window; targets relative to it from here on
        d["follow"] = ft.follow(d["m"], frame(cfg))
        d["delta"] = d["delta"] - d["follow"]
    results: Dict[str, Dict] = {}
    base = G(output_frame=frame(cfg))
    fit_norm(base, train)
    start_still(base)
    if any(v != "plaincam" for v in variants):
        pretrain(cfg, base, train, run, "pretrain")
    ae = train_ae(cfg, train, base.norm.out_std, run)
    torch.save(ae.state_dict(), out / "trajectory_ae.pt")
    run.info(f"trajectory AE checksum {sum(float(p.double().sum()) for p in ae.parameters()):.10e}")

    def finish(model: G, name: str, steps: int, eval_set: Dict[str, Tensor]) -> None:
        y_hat, y = predict(model, eval_set)
        results[name] = dict(losses.g_metrics(ae, y_hat, y), steps=steps, test_windows=int(y.shape[0]),
                             **amplitude_by_emotion(y_hat, y, eval_set["emotion"]))
        run.info(f"{name}: {results[name]}")
        save(model, out / f"{name}.safetensors", cfg, dataset, name, steps, results[name])

    if "pretrain" in variants:
        finish(base, "pretrain", cfg.pretrain_steps, test)
    for name, uses in ADV_VARIANTS.items():
        if name in variants:
            model = copy.deepcopy(base)
            adversarial(cfg, model, ae, train, uses, run, name)
            finish(model, name, cfg.pretrain_steps + cfg.adv_steps, test)
            if name == "g_no_shp" and "emocam" in variants:
                results["emocam"] = dict(results[name], same_as="g_no_shp")
                save(model, out / "emocam.safetensors", cfg, dataset, "emocam", cfg.pretrain_steps + cfg.adv_steps,
                     results["emocam"])
    if "plaincam" in variants:
        model = G(output_frame=frame(cfg))
        start_still(model)
        plain_train = plain(train)
        del train
        fit_norm(model, plain_train)
        model.norm.out_std.copy_(base.norm.out_std)
        run.info(f"plaincam: {plain_train['m'].shape[0]} windows with E = 1")
        p_steps, a_steps = cfg.plain_pretrain_steps or cfg.pretrain_steps, cfg.plain_adv_steps or cfg.adv_steps
        pretrain(cfg, model, plain_train, run, "plaincam", p_steps)
        adversarial(cfg, model, ae, plain_train, ADV_VARIANTS["g"], run, "plaincam", a_steps)
        finish(model, "plaincam", p_steps + a_steps, test)
    run.finish({"variants": results})
    return results
